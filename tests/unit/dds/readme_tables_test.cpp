// SPDX-License-Identifier: Apache-2.0
// The README's "Topics and QoS" tables say what the code does: one row per topic of
// dds::kAllTopics with its type and QoS profile, and per profile the reliability, durability and
// history that writer_qos gives.
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "streak/dds/naming.hpp"
#include "streak/dds/qos.hpp"
#include "streak/dds/topics.hpp"

namespace streak::dds {
namespace {
namespace fdds = eprosima::fastdds::dds;

using Row = std::vector<std::string>;  // the cells of a Markdown table row, trimmed

Row cells_of(const std::string& line) {
  Row cells;
  std::size_t start = 1;  // after the leading '|'
  for (std::size_t bar = line.find('|', start); bar != std::string::npos;
       bar = line.find('|', start)) {
    std::string cell = line.substr(start, bar - start);
    cell.erase(0, cell.find_first_not_of(' '));
    cell.erase(cell.find_last_not_of(' ') + 1);
    cells.push_back(cell);
    start = bar + 1;
  }
  return cells;
}

// The rows of the README table whose header row starts with `first_header`, keyed by first cell.
std::map<std::string, Row> readme_table(const std::string& first_header) {
  std::ifstream in(STREAK_README);
  EXPECT_TRUE(in.good()) << STREAK_README;
  std::map<std::string, Row> rows;
  bool inside = false;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind('|', 0) != 0) {
      if (inside) break;
      continue;
    }
    const Row cells = cells_of(line);
    if (!inside) {
      inside = !cells.empty() && cells[0] == first_header;
      continue;
    }
    if (cells[0].rfind("---", 0) == 0) continue;
    rows[cells[0]] = cells;
  }
  return rows;
}

std::string readme_profile(QosProfile profile) {
  std::string name = profile_name(profile);
  for (char& c : name) c = c == '-' ? ' ' : c;  // "durable-stream" reads "durable stream"
  return name;
}

// Calls check(topic name, its QoS profile, its IDL type name) for every topic of the table;
// returns how many there are.
template <class Check>
std::size_t for_each_topic(const Check& check) {
  std::size_t n_topics = 0;
  from_all_topics([&](const auto&... def) {
    const auto one = [&](const auto& topic) {
      ++n_topics;
      using TypeSupport = typename std::decay_t<decltype(topic)>::TypeSupport;
      check(std::string(topic.name), topic.qos, std::string(TypeSupport().getName()));
    };
    (one(def), ...);
    return 0;
  });
  return n_topics;
}

TEST(ReadmeTablesTest, EveryTopicHasItsRowWithItsTypeAndProfile) {
  const std::map<std::string, Row> rows = readme_table("topic");
  const std::size_t n_topics =
      for_each_topic([&](const std::string& name, QosProfile qos, const std::string& type) {
        const auto row = rows.find(fmt::format("`{}`", name));
        ASSERT_NE(row, rows.end()) << name << " has no row in the README";
        ASSERT_GE(row->second.size(), 3U) << name;
        EXPECT_EQ(row->second[1], fmt::format("`{}`", type.substr(type.rfind(':') + 1))) << name;
        EXPECT_EQ(row->second[2], readme_profile(qos)) << name;
      });
  EXPECT_EQ(rows.size(), n_topics) << "the README lists a topic the code does not have";
}

// The ROS 2 mapping table: per topic its ROS 2 name, the DDS topic and type of --naming ros2,
// the IDL type and a .msg of ros2/streak_msgs that exists.
TEST(ReadmeTablesTest, EveryTopicHasItsRos2RowWithTheWireNamesAndAMessage) {
  const std::map<std::string, Row> rows = readme_table("ROS 2 topic");
  const std::size_t n_topics =
      for_each_topic([&](const std::string& name, QosProfile, const std::string& type) {
        const std::string message = type.substr(type.rfind(':') + 1);
        const auto row = rows.find(fmt::format("`{}`", ros2_topic_name(name)));
        ASSERT_NE(row, rows.end()) << name << " has no row in the README's ROS 2 table";
        ASSERT_GE(row->second.size(), 5U) << name;
        EXPECT_EQ(row->second[1], fmt::format("`{}`", dds_topic_name(name, Naming::kRos2)));
        EXPECT_EQ(row->second[2], fmt::format("`{}`", dds_type_name(type, Naming::kRos2)));
        EXPECT_EQ(row->second[3], fmt::format("`{}`", type));
        EXPECT_EQ(row->second[4], fmt::format("`{}`", ros2_message_name(type)));
        EXPECT_TRUE(
            std::filesystem::exists(std::filesystem::path(STREAK_ROS2_MSGS) / (message + ".msg")))
            << message << ".msg is missing from ros2/streak_msgs/msg";
      });
  EXPECT_EQ(rows.size(), n_topics) << "the README's ROS 2 table lists a topic the code lacks";
}

std::string history_of(const fdds::DataWriterQos& qos) {
  return qos.history().kind == fdds::KEEP_ALL_HISTORY_QOS
             ? fmt::format("KEEP_ALL, max {}", qos.resource_limits().max_samples)
             : fmt::format("KEEP_LAST {}", qos.history().depth);
}

TEST(ReadmeTablesTest, EveryProfileHasItsRowWithItsPolicies) {
  const std::map<std::string, Row> rows = readme_table("profile");
  const QosProfile profiles[] = {QosProfile::kStream,       QosProfile::kDurableStream,
                                 QosProfile::kRecentStream, QosProfile::kControl,
                                 QosProfile::kLatest,       QosProfile::kReplayable,
                                 QosProfile::kStatus};
  for (const QosProfile profile : profiles) {
    const auto row = rows.find(readme_profile(profile));
    ASSERT_NE(row, rows.end()) << profile_name(profile) << " has no row in the README";
    ASSERT_GE(row->second.size(), 4U);
    const fdds::DataWriterQos qos = writer_qos(profile);
    EXPECT_EQ(row->second[1],
              qos.reliability().kind == fdds::RELIABLE_RELIABILITY_QOS ? "RELIABLE" : "BEST_EFFORT")
        << profile_name(profile);
    EXPECT_EQ(row->second[2], qos.durability().kind == fdds::TRANSIENT_LOCAL_DURABILITY_QOS
                                  ? "TRANSIENT_LOCAL"
                                  : "VOLATILE")
        << profile_name(profile);
    EXPECT_EQ(row->second[3].rfind(history_of(qos), 0), 0U)
        << profile_name(profile) << ": the README says " << row->second[3] << ", the code "
        << history_of(qos);
  }
  EXPECT_EQ(rows.size(), std::size(profiles)) << "the README lists a profile the code lacks";
}

}  // namespace
}  // namespace streak::dds
