// SPDX-License-Identifier: Apache-2.0
// The wire names of the naming modes are rmw_fastrtps's for a ROS 2 topic and message: the DDS
// topic is "rt" + the fully qualified ROS 2 name, the type "<package>::msg::dds_::<Message>_";
// plain mode keeps the topic table's and the IDL's names. Every topic of the table maps.
#include "streak/dds/naming.hpp"

#include <algorithm>
#include <cctype>
#include <set>
#include <string>

#include <gtest/gtest.h>

#include "streak/dds/topics.hpp"

namespace streak::dds {
namespace {

TEST(NamingTest, Ros2TopicsTakeRmwsPrefixBeforeTheFullyQualifiedName) {
  EXPECT_EQ(dds_topic_name("streak/predict/relocations", Naming::kRos2),
            "rt/streak/predict/relocations");
  EXPECT_EQ(ros2_topic_name("streak/predict/relocations"), "/streak/predict/relocations");
  EXPECT_EQ(dds_topic_name("streak/predict/relocations", Naming::kPlain),
            "streak/predict/relocations");
}

TEST(NamingTest, Ros2TypesAreThePackagesDdsNamesWithTheTrailingUnderscore) {
  EXPECT_EQ(dds_type_name("streak::msg::RelocationPrediction", Naming::kRos2),
            "streak_msgs::msg::dds_::RelocationPrediction_");
  EXPECT_EQ(dds_type_name("streak::msg::RelocationPrediction", Naming::kPlain),
            "streak::msg::RelocationPrediction");
  EXPECT_EQ(ros2_message_name("streak::msg::GraphState"), "streak_msgs/msg/GraphState");
}

TEST(NamingTest, ParsesPlainAndRos2Only) {
  EXPECT_EQ(*parse_naming("plain"), Naming::kPlain);
  EXPECT_EQ(*parse_naming("ros2"), Naming::kRos2);
  EXPECT_FALSE(parse_naming("ROS2").ok());
  EXPECT_STREQ(naming_name(Naming::kRos2), "ros2");
}

TEST(NamingTest, EveryTopicOfTheTableHasADistinctValidRos2Name) {
  std::set<std::string> names;
  from_all_topics([&](const auto&... def) {
    const auto check = [&](const auto& topic) {
      using TypeSupport = typename std::decay_t<decltype(topic)>::TypeSupport;
      const std::string name = dds_topic_name(topic.name, Naming::kRos2);
      // ROS 2 name tokens: alphanumerics and underscores, not starting with a digit.
      EXPECT_TRUE(std::all_of(name.begin(), name.end(), [](char c) {
        return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_' || c == '/';
      })) << name;
      EXPECT_EQ(name.find("//"), std::string::npos) << name;
      names.insert(name);
      const std::string type = dds_type_name(TypeSupport().getName(), Naming::kRos2);
      EXPECT_EQ(type.rfind("streak_msgs::msg::dds_::", 0), 0U) << type;
    };
    (check(def), ...);
    return 0;
  });
  EXPECT_EQ(names.size(), std::tuple_size_v<decltype(kAllTopics)>);
}

TEST(NamingDeathTest, ATypeOutsideTheModuleIsABrokenInvariant) {
  EXPECT_DEATH(dds_type_name("other::Type", Naming::kRos2), "not a type of the module");
}

}  // namespace
}  // namespace streak::dds
