// SPDX-License-Identifier: Apache-2.0
// What a rolling upgrade can do under Fast DDS 2.9 (README, "Type evolution"). Every IDL type is
// @final, which Fast CDR 1.0 writes as plain XCDR1, and Fast DDS 2.9 (no TypeObject) matches a
// writer and a reader by topic and type name alone. So a host of the next version, whose
// GraphState has a field appended, still feeds a host of this version: the old reader takes the
// fields it knows and ignores the trailing bytes. A field appended to a struct inside a sequence
// is different: XCDR1 has no length before each element, so the old reader cuts the elements at
// the wrong places. Both run in each naming mode (the types go by their ROS 2 names there).
#include <gtest/gtest.h>
#include <next_versionPubSubTypes.h>

#include "dds_test_support.hpp"
#include "streak/dds/topics.hpp"
#include "streak/dds/writer.hpp"

namespace streak::testing {
namespace {

namespace fdds = eprosima::fastdds::dds;

// The next version under the current type's name, as the next release's streak_idl would be.
struct NextGraphStatePubSubType : streak_next::msg::GraphStatePubSubType {
  using type = streak_next::msg::GraphState;
  NextGraphStatePubSubType() { setName(msg::GraphStatePubSubType().getName()); }
};
struct NextRelocationPredictionPubSubType : streak_next::msg::RelocationPredictionPubSubType {
  using type = streak_next::msg::RelocationPrediction;
  NextRelocationPredictionPubSubType() { setName(msg::RelocationPredictionPubSubType().getName()); }
};

constexpr dds::TopicDef<NextGraphStatePubSubType> kNextGraphStates{
    .name = dds::topics::kGraphStates.name,
    .qos = dds::topics::kGraphStates.qos,
    .summary = "the next version's graph states",
    .writers = dds::topics::kGraphStates.writers,
    .readers = dds::topics::kGraphStates.readers};

constexpr int kDomainPlain = 212;
constexpr int kDomainRos2 = 213;

std::unique_ptr<dds::ServiceContext> context(dds::Naming naming, const char* name) {
  dds::DdsConfig config;
  config.domain_id = naming == dds::Naming::kPlain ? kDomainPlain : kDomainRos2;
  config.transport = dds::Transport::kLoopback;
  config.participant_name = name;
  config.naming = naming;
  auto ctx = dds::ServiceContext::create(config);
  EXPECT_TRUE(ctx.ok()) << (ctx.ok() ? "" : ctx.error().message);
  return ctx.ok() ? std::move(*ctx) : nullptr;
}

streak_next::msg::GraphState next_state() {
  streak_next::msg::GraphState state;
  state.household("household1");
  state.session(2);
  state.split(1);
  state.day(3);
  state.tick(41);
  state.time_min(615.0);
  state.seq(977);
  state.parent({-1, 0, 0, 2, -1, 4});
  state.day_end(true);
  state.confidence(0.75F);
  return state;
}

class TypeEvolutionTest : public ::testing::TestWithParam<dds::Naming> {};

TEST_P(TypeEvolutionTest, TopicsGoByTheNamesOfTheNamingMode) {
  auto sut = context(GetParam(), "evolution-names");
  ASSERT_NE(sut, nullptr);
  auto topic = sut->topic(dds::topics::kPredictions);
  ASSERT_TRUE(topic.ok()) << topic.error().message;
  const bool ros2 = GetParam() == dds::Naming::kRos2;
  EXPECT_EQ((*topic)->get_name(),
            ros2 ? "rt/streak/predict/relocations" : "streak/predict/relocations");
  EXPECT_EQ((*topic)->get_type_name(), ros2 ? "streak_msgs::msg::dds_::RelocationPrediction_"
                                            : "streak::msg::RelocationPrediction");
  EXPECT_FALSE(sut->participant()->find_type((*topic)->get_type_name()).empty());
}

TEST_P(TypeEvolutionTest, ReaderOfThisGraphStateReadsAWriterThatAppendedAField) {
  auto upgraded = context(GetParam(), "evolution-next");
  auto current = context(GetParam(), "evolution-current");
  ASSERT_NE(upgraded, nullptr);
  ASSERT_NE(current, nullptr);
  Collector<msg::GraphStatePubSubType> sut(*current, dds::topics::kGraphStates);
  auto writer = dds::Writer<NextGraphStatePubSubType>::create(*upgraded, kNextGraphStates);
  ASSERT_TRUE(writer.ok()) << writer.error().message;
  ASSERT_TRUE((*writer)->wait_for_readers(1, std::chrono::seconds(30)));
  const streak_next::msg::GraphState sent = next_state();
  ASSERT_TRUE((*writer)->write(sent).ok());
  ASSERT_TRUE(wait_until([&] { return sut.size() == 1; }));
  const msg::GraphState got = sut.items().front();
  EXPECT_EQ(got.household(), sent.household());
  EXPECT_EQ(got.session(), sent.session());
  EXPECT_EQ(got.split(), sent.split());
  EXPECT_EQ(got.day(), sent.day());
  EXPECT_EQ(got.tick(), sent.tick());
  EXPECT_EQ(got.time_min(), sent.time_min());
  EXPECT_EQ(got.seq(), sent.seq());
  EXPECT_EQ(got.parent(), sent.parent());
  EXPECT_EQ(got.day_end(), sent.day_end());
}

INSTANTIATE_TEST_SUITE_P(BothNamings, TypeEvolutionTest,
                         ::testing::Values(dds::Naming::kPlain, dds::Naming::kRos2),
                         [](const auto& param_info) {
                           return std::string(dds::naming_name(param_info.param));
                         });

// No participant: the bytes a next-version writer would send, read by this version's type.
TEST(TypeEvolutionPayloadTest, AFieldAppendedToAStructInASequenceIsNotReadByThisVersion) {
  streak_next::msg::RelocationPrediction sent;
  sent.household("household0");
  sent.request_id(7);
  sent.model_version(3);
  for (std::int32_t i = 0; i < 3; ++i) {
    streak_next::msg::ObjectRelocation move;
    move.node(10 + i);
    move.object_id(100 + i);
    move.from_node(1);
    move.to_node(2 + i);
    move.probability(0.5F);
    move.step(static_cast<std::uint32_t>(i));
    move.minutes_ahead(10.0F * static_cast<float>(i + 1));
    move.uncertainty(0.25F);
    sent.relocations().push_back(move);
  }
  NextRelocationPredictionPubSubType next;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(next.getSerializedSizeProvider(&sent)());
  ASSERT_TRUE(next.serialize(&sent, &payload));

  msg::RelocationPredictionPubSubType sut;
  msg::RelocationPrediction got;
  // Not an error but wrong data: the first element is read right, the second starts inside the
  // first one's appended field (and the bytes left over at the end are ignored).
  ASSERT_TRUE(sut.deserialize(&payload, &got));
  ASSERT_EQ(got.relocations().size(), 3U);
  EXPECT_EQ(got.relocations()[0].node(), 10);
  EXPECT_EQ(got.relocations()[0].minutes_ahead(), 10.0F);
  EXPECT_NE(got.relocations()[1].node(), 11)
      << "a field appended inside a sequence was read right: the README's upgrade rule is stale";
}

}  // namespace
}  // namespace streak::testing
