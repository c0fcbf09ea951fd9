// SPDX-License-Identifier: Apache-2.0
// The permissions generated from the topic table grant each role exactly its topics: the echo
// observer subscribes to every topic and publishes none, the robot publishes raw observations and
// prediction requests and reads predictions and day scores, every service publishes status and
// rejects.
#include "security_documents.hpp"

#include <regex>
#include <set>

#include <gtest/gtest.h>

#include "streak/dds/topics.hpp"

namespace streak::security {
namespace {

// The topics inside the <publish> or <subscribe> element of a permissions document.
std::set<std::string> topics_in(const std::string& xml, const std::string& element) {
  std::set<std::string> topics;
  const auto begin = xml.find("<" + element + ">");
  if (begin == std::string::npos) return topics;
  const auto end = xml.find("</" + element + ">", begin);
  const std::string block = xml.substr(begin, end - begin);
  const std::regex topic("<topic>([^<]*)</topic>");
  for (auto it = std::sregex_iterator(block.begin(), block.end(), topic);
       it != std::sregex_iterator(); ++it) {
    topics.insert((*it)[1]);
  }
  return topics;
}

std::string permissions_of(dds::Role role) {
  const Grant grant{dds::role_name(role), role, "CN=x,O=STREAK", "2026-01-01T00:00:00",
                    "2036-01-01T00:00:00"};
  auto xml = permissions_xml(grant);
  EXPECT_TRUE(xml.ok());
  return xml.ok() ? *xml : "";
}

TEST(SecurityDocumentsTest, EchoSubscribesToEveryTopicAndPublishesNone) {
  const std::string sut = permissions_of(dds::Role::kEcho);
  EXPECT_TRUE(topics_in(sut, "publish").empty());
  EXPECT_EQ(topics_in(sut, "subscribe").size(), dds::kTopicAccess.size());
  EXPECT_NE(sut.find("<default>DENY</default>"), std::string::npos);
}

TEST(SecurityDocumentsTest,
     RobotPublishesObservationsClockAndRequestsAndReadsPredictionsAndScores) {
  const std::string sut = permissions_of(dds::Role::kRobot);
  EXPECT_EQ(topics_in(sut, "publish"),
            (std::set<std::string>{dds::topics::kRawObservations.name, dds::topics::kClock.name,
                                   dds::topics::kPredictionRequests.name}));
  EXPECT_EQ(topics_in(sut, "subscribe"),
            (std::set<std::string>{dds::topics::kPredictions.name, dds::topics::kDayScores.name}));
}

TEST(SecurityDocumentsTest, Ros2NamingGrantsTheRtTopicsAndNoPlainOnes) {
  Grant grant{"robot", dds::Role::kRobot, "CN=robot,O=STREAK", "2026-01-01T00:00:00",
              "2036-01-01T00:00:00"};
  grant.naming = dds::Naming::kRos2;
  auto sut = permissions_xml(grant);
  ASSERT_TRUE(sut.ok());
  EXPECT_EQ(topics_in(*sut, "publish"),
            (std::set<std::string>{"rt/streak/observations/raw", "rt/streak/clock",
                                   "rt/streak/predict/request"}));
  EXPECT_EQ(topics_in(*sut, "subscribe"),
            (std::set<std::string>{"rt/streak/predict/relocations", "rt/streak/predict/scores"}));
  // The governance's one topic rule (topic_expression *) covers both namings.
  EXPECT_NE(governance_xml().find("<topic_expression>*</topic_expression>"), std::string::npos);
}

TEST(SecurityDocumentsTest, OnlyTrainPublishesSnapshotsAndEveryServiceItsStatus) {
  for (const dds::Role role : dds::kRoles) {
    SCOPED_TRACE(dds::role_name(role));
    const auto published = topics_in(permissions_of(role), "publish");
    EXPECT_EQ(published.count(dds::topics::kModelSnapshots.name),
              role == dds::Role::kTrain ? 1u : 0u);
    const bool service = role != dds::Role::kEcho && role != dds::Role::kRobot;
    EXPECT_EQ(published.count(dds::topics::kStatus.name), service ? 1u : 0u);
    EXPECT_EQ(published.count(dds::topics::kRejects.name), service ? 1u : 0u);
  }
}

TEST(SecurityDocumentsTest, BadValidityOrEmptySubjectIsAConfigError) {
  Grant grant{"graph", dds::Role::kGraph, "CN=graph,O=STREAK", "2026-01-01", "2036-01-01T00:00:00"};
  EXPECT_FALSE(permissions_xml(grant).ok());
  grant.not_before = "2026-01-01T00:00:00";
  grant.subject.clear();
  EXPECT_FALSE(permissions_xml(grant).ok());
}

TEST(SecurityDocumentsTest, GovernanceRefusesUnauthenticatedParticipantsAndEncrypts) {
  const std::string sut = governance_xml();
  EXPECT_NE(sut.find("<allow_unauthenticated_participants>false"), std::string::npos);
  EXPECT_NE(sut.find("<enable_join_access_control>true"), std::string::npos);
  EXPECT_NE(sut.find("<data_protection_kind>ENCRYPT"), std::string::npos);
  EXPECT_NE(sut.find("<discovery_protection_kind>ENCRYPT"), std::string::npos);
}

TEST(SecurityDocumentsTest, GovernanceSignsEveryRtpsMessageOnlyWhenSignIsAskedFor) {
  const std::string sign = governance_xml(RtpsProtection::kSign);
  EXPECT_NE(sign.find("<rtps_protection_kind>SIGN</rtps_protection_kind>"), std::string::npos);
  std::string none = governance_xml();
  EXPECT_EQ(governance_xml(RtpsProtection::kNone), none);
  const auto at = none.find("<rtps_protection_kind>NONE</rtps_protection_kind>");
  ASSERT_NE(at, std::string::npos);
  none.replace(at, std::char_traits<char>::length("<rtps_protection_kind>NONE"),
               "<rtps_protection_kind>SIGN");
  EXPECT_EQ(none, sign);  // that one element is the only difference
}

TEST(SecurityDocumentsTest, RtpsProtectionIsSignOrNoneInTheGovernancesSpelling) {
  EXPECT_EQ(parse_rtps_protection("SIGN").value(), RtpsProtection::kSign);
  EXPECT_EQ(parse_rtps_protection("NONE").value(), RtpsProtection::kNone);
  for (const char* bad : {"sign", "ENCRYPT", ""}) {
    SCOPED_TRACE(bad);
    EXPECT_FALSE(parse_rtps_protection(bad).ok());
  }
}

}  // namespace
}  // namespace streak::security
