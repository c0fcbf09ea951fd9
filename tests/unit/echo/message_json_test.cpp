// SPDX-License-Identifier: Apache-2.0
// The JSON view of every message type: the IDL field names as keys (no more, no fewer),
// sequences as arrays (nested structs as objects), enums as their IDL names and an enum value
// outside the IDL as its number.
#include "message_json.hpp"

#include <set>
#include <string>

#include <gtest/gtest.h>

#include "topic_table.hpp"

namespace streak::echo {
namespace {

using nlohmann::json;

std::set<std::string> keys_of(const json& j) {
  std::set<std::string> keys;
  for (const auto& [key, value] : j.items()) keys.insert(key);
  return keys;
}

TEST(MessageJsonTest, ObservationHasEveryFieldAndEnumNames) {
  msg::Observation m;
  m.household("household0");
  m.seq(42);
  m.split(msg::SPLIT_TEST);
  m.day(2);
  m.time_min(450.5);
  m.object_id(1001);
  m.relation(msg::RELATION_ON);
  m.location_id(207);
  const json sut = to_json(m);
  EXPECT_EQ(keys_of(sut), (std::set<std::string>{"household", "seq", "split", "day", "time_min",
                                                 "object_id", "relation", "location_id"}));
  EXPECT_EQ(sut["household"], "household0");
  EXPECT_EQ(sut["seq"], 42);
  EXPECT_EQ(sut["split"], "SPLIT_TEST");
  EXPECT_EQ(sut["relation"], "RELATION_ON");
  EXPECT_EQ(sut["time_min"], 450.5);
  EXPECT_EQ(sut["location_id"], 207);
}

TEST(MessageJsonTest, RobotObservationAndClockHaveEveryField) {
  msg::RobotObservation m;
  m.household("household1");
  m.seq(12);
  m.stamp_s(1798959600.5);
  m.object_id(1001);
  m.relation(msg::RELATION_INSIDE);
  m.location_id(207);
  const json sut = to_json(m);
  EXPECT_EQ(keys_of(sut), (std::set<std::string>{"household", "seq", "stamp_s", "object_id",
                                                 "relation", "location_id"}));
  EXPECT_EQ(sut["stamp_s"], 1798959600.5);
  EXPECT_EQ(sut["relation"], "RELATION_INSIDE");
  msg::RobotClock clock;
  clock.stamp_s(1798959660.0);
  clock.last_seq(12);
  EXPECT_EQ(to_json(clock), (json{{"stamp_s", 1798959660.0}, {"last_seq", 12}}));
}

TEST(MessageJsonTest, EnumValueOutsideTheIdlStaysItsNumber) {
  msg::Observation m;
  m.relation(static_cast<msg::Relation>(7));
  EXPECT_EQ(to_json(m)["relation"], 7);
}

TEST(MessageJsonTest, SessionEventKindIsItsName) {
  msg::SessionEvent m;
  m.kind(msg::SESSION_END);
  m.n_items(108);
  const json sut = to_json(m);
  EXPECT_EQ(sut["kind"], "SESSION_END");
  EXPECT_EQ(sut["n_items"], 108);
  EXPECT_EQ(keys_of(sut),
            (std::set<std::string>{"household", "session", "kind", "split", "day", "first_time_min",
                                   "last_time_min", "seq", "last_seq", "n_items", "n_train_days",
                                   "n_test_days"}));
}

TEST(MessageJsonTest, GraphStateAndDeltaCarryArrays) {
  msg::GraphState state;
  state.parent({-1, 0, 0, 2});
  state.tick(5);
  state.day_end(true);
  const json sut = to_json(state);
  EXPECT_EQ(sut["parent"], json::array({-1, 0, 0, 2}));
  EXPECT_EQ(sut["tick"], 5);
  EXPECT_EQ(sut["day_end"], true);
  EXPECT_EQ(keys_of(sut), (std::set<std::string>{"household", "session", "split", "day", "tick",
                                                 "time_min", "seq", "parent", "day_end"}));

  msg::GraphDelta delta;
  msg::NodeChange change;
  change.node(3);
  change.old_parent(2);
  change.new_parent(1);
  change.change_type(1);
  delta.changes({change, change});
  const json d = to_json(delta);
  ASSERT_TRUE(d["changes"].is_array());
  ASSERT_EQ(d["changes"].size(), 2u);
  EXPECT_EQ(d["changes"][0],
            (json{{"node", 3}, {"old_parent", 2}, {"new_parent", 1}, {"change_type", 1}}));
}

TEST(MessageJsonTest, SamplesAndTrainingSetsNestTheirSamples) {
  msg::TrainingSample sample;
  sample.before({-1, 0});
  sample.after({-1, 1});
  const json s = to_json(sample);
  EXPECT_EQ(s["before"], json::array({-1, 0}));
  EXPECT_EQ(s["after"], json::array({-1, 1}));
  EXPECT_EQ(keys_of(s),
            (std::set<std::string>{"household", "session", "split", "day", "index_in_day", "seq",
                                   "time_min", "before", "after"}));

  msg::WeightedSample weighted;
  weighted.weight(0.5F);
  weighted.before({-1, 0});
  msg::TrainingSet set;
  set.session(2);
  set.n_replay(1);
  set.samples({weighted});
  const json t = to_json(set);
  EXPECT_EQ(keys_of(t), (std::set<std::string>{"session", "household", "chunk", "n_chunks",
                                               "n_samples", "n_replay", "samples"}));
  ASSERT_EQ(t["samples"].size(), 1u);
  EXPECT_EQ(t["samples"][0]["weight"], 0.5);
  EXPECT_EQ(t["samples"][0]["before"], json::array({-1, 0}));
  EXPECT_TRUE(t["samples"][0].contains("source_session"));
}

TEST(MessageJsonTest, ModelMessagesHaveEveryField) {
  msg::ModelSnapshot snapshot;
  snapshot.version(3);
  snapshot.strategy("streak");
  snapshot.parameters({0.5F, -0.25F});
  const json m = to_json(snapshot);
  EXPECT_EQ(keys_of(m), (std::set<std::string>{"version", "session", "strategy", "n_nodes",
                                               "hidden", "parameters", "train_seconds"}));
  EXPECT_EQ(m["parameters"], json::array({0.5, -0.25}));
  EXPECT_EQ(m["strategy"], "streak");

  msg::SampleFeatures features;
  msg::SampleFeature feature;
  feature.feature({1.0F, 2.0F});
  features.features({feature});
  const json f = to_json(features);
  ASSERT_TRUE(f["features"].is_array());
  EXPECT_EQ(f["features"][0]["feature"], json::array({1.0, 2.0}));

  msg::TrainingProgress progress;
  progress.state("training");
  progress.epoch(4);
  const json p = to_json(progress);
  EXPECT_EQ(p["state"], "training");
  EXPECT_EQ(p["epoch"], 4);
  EXPECT_EQ(keys_of(p), (std::set<std::string>{"session", "epoch", "n_epochs", "n_samples", "loss",
                                               "elapsed_seconds", "eta_seconds", "state"}));
}

TEST(MessageJsonTest, PredictionsNestTheirRelocations) {
  msg::PredictionRequest request;
  request.request_id(7);
  request.n_steps(3);
  request.parent({-1, 0});
  const json r = to_json(request);
  EXPECT_EQ(keys_of(r),
            (std::set<std::string>{"household", "request_id", "time_min", "n_steps", "parent"}));
  EXPECT_EQ(r["request_id"], 7);

  msg::ObjectRelocation move;
  move.node(4);
  move.object_id(1004);
  move.from_node(1);
  move.to_node(2);
  move.probability(0.75F);
  move.step(1);
  move.minutes_ahead(20.0F);
  msg::RelocationPrediction prediction;
  prediction.household("household1");
  prediction.model_version(2);
  prediction.relocations({move});
  const json sut = to_json(prediction);
  EXPECT_EQ(keys_of(sut), (std::set<std::string>{"household", "request_id", "split", "day", "tick",
                                                 "time_min", "model_version", "relocations"}));
  ASSERT_EQ(sut["relocations"].size(), 1u);
  EXPECT_EQ(sut["relocations"][0], (json{{"node", 4},
                                         {"object_id", 1004},
                                         {"from_node", 1},
                                         {"to_node", 2},
                                         {"probability", 0.75},
                                         {"step", 1},
                                         {"minutes_ahead", 20.0}}));
}

TEST(MessageJsonTest, DayScoresCarryTheirCountsPerLookahead) {
  msg::OutcomeCounts ten_minutes;
  ten_minutes.n_moved_correct(3);
  ten_minutes.n_moved_wrong(1);
  ten_minutes.n_moved_missed(5);
  ten_minutes.n_unmoved_wrong(2);
  ten_minutes.n_unmoved_correct(900);
  msg::DayScore score;
  score.household("household2");
  score.session(2);
  score.split(1);
  score.day(4);
  score.model_version(3);
  score.n_ticks(140);
  score.by_lookahead({ten_minutes, msg::OutcomeCounts{}});
  const json sut = to_json(score);
  EXPECT_EQ(keys_of(sut), (std::set<std::string>{"household", "session", "split", "day",
                                                 "model_version", "n_ticks", "by_lookahead"}));
  EXPECT_EQ(sut["model_version"], 3);
  EXPECT_EQ(sut["n_ticks"], 140);
  ASSERT_EQ(sut["by_lookahead"].size(), 2u);
  EXPECT_EQ(sut["by_lookahead"][0], (json{{"n_moved_correct", 3},
                                          {"n_moved_wrong", 1},
                                          {"n_moved_missed", 5},
                                          {"n_unmoved_wrong", 2},
                                          {"n_unmoved_correct", 900}}));
}

TEST(MessageJsonTest, StatusAndRejectHaveEveryField) {
  msg::ServiceStatus status;
  status.service("predict");
  status.state(msg::STATE_IDLE);
  msg::UnauthenticatedPeer peer;
  peer.role("train");
  peer.waiting_ms(16000);
  status.unauthenticated_peers().push_back(peer);
  const json s = to_json(status);
  EXPECT_EQ(s["state"], "STATE_IDLE");
  EXPECT_EQ(keys_of(s), (std::set<std::string>{"service", "state", "uptime_ms", "n_received",
                                               "n_published", "n_rejected", "detail", "participant",
                                               "unauthenticated_peers"}));
  ASSERT_EQ(s["unauthenticated_peers"].size(), 1u);
  EXPECT_EQ(s["unauthenticated_peers"][0]["role"], "train");
  EXPECT_EQ(s["unauthenticated_peers"][0]["waiting_ms"], 16000);
  EXPECT_EQ(keys_of(s["unauthenticated_peers"][0]),
            (std::set<std::string>{"participant", "name", "role", "waiting_ms", "topics"}));
  msg::Reject reject;
  reject.reason("parent vector has 3 entries, expected 4");
  reject.n_rejected(1);
  const json r = to_json(reject);
  EXPECT_EQ(r["reason"], "parent vector has 3 entries, expected 4");
  EXPECT_EQ(keys_of(r),
            (std::set<std::string>{"service", "topic", "source", "reason", "n_rejected"}));
}

TEST(EchoTopicTableTest, NamesEveryTopicWithItsTypeAndProfile) {
  const auto& sut = echo_topics();
  std::set<std::string> names;
  for (const auto& topic : sut) {
    names.insert(topic.name);
    EXPECT_EQ(topic.type_name.rfind("streak::msg::", 0), 0u) << topic.type_name;
    EXPECT_TRUE(topic.subscribe) << topic.name;
  }
  EXPECT_EQ(names.size(), sut.size());
  for (const char* name :
       {"streak/observations/raw", "streak/clock", "streak/observations", "streak/session",
        "streak/graph/delta", "streak/graph/state", "streak/samples", "streak/samples/session",
        "streak/buffer/training_set", "streak/model/snapshot", "streak/model/features",
        "streak/train/progress", "streak/predict/request", "streak/predict/relocations",
        "streak/predict/scores", "streak/status", "streak/rejects"}) {
    EXPECT_EQ(names.count(name), 1u) << name;
  }
  const EchoTopic* snapshot = find_echo_topic("streak/model/snapshot");
  ASSERT_NE(snapshot, nullptr);
  EXPECT_EQ(snapshot->type_name, "streak::msg::ModelSnapshot");
  EXPECT_STREQ(profile_name(snapshot->qos), "latest");
  EXPECT_EQ(find_echo_topic("streak/nope"), nullptr);
}

}  // namespace
}  // namespace streak::echo
