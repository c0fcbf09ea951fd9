// SPDX-License-Identifier: Apache-2.0
// JSON views of the pipeline messages (see message_json.hpp).
#include "message_json.hpp"

namespace streak::echo {
namespace {

using nlohmann::json;

// An enum as its name, or as its number when the wire carried a value outside the enum.
template <class Enum>
json enum_json(Enum value) {
  const char* name = enum_name(value);
  if (name != nullptr) return name;
  return static_cast<std::uint32_t>(value);
}

template <class T>
json array_of(const std::vector<T>& items) {
  json out = json::array();
  for (const T& item : items) out.push_back(to_json(item));
  return out;
}

}  // namespace

const char* enum_name(msg::Relation value) {
  switch (value) {
    case msg::RELATION_INSIDE: return "RELATION_INSIDE";
    case msg::RELATION_ON: return "RELATION_ON";
  }
  return nullptr;
}

const char* enum_name(msg::Split value) {
  switch (value) {
    case msg::SPLIT_TRAIN: return "SPLIT_TRAIN";
    case msg::SPLIT_TEST: return "SPLIT_TEST";
  }
  return nullptr;
}

const char* enum_name(msg::SessionEventKind value) {
  switch (value) {
    case msg::SESSION_BEGIN: return "SESSION_BEGIN";
    case msg::DAY_BEGIN: return "DAY_BEGIN";
    case msg::DAY_END: return "DAY_END";
    case msg::SESSION_END: return "SESSION_END";
    case msg::TRAIN_END: return "TRAIN_END";
    case msg::TIME_ADVANCE: return "TIME_ADVANCE";
  }
  return nullptr;
}

const char* enum_name(msg::ServiceState value) {
  switch (value) {
    case msg::STATE_STARTING: return "STATE_STARTING";
    case msg::STATE_RUNNING: return "STATE_RUNNING";
    case msg::STATE_BUSY: return "STATE_BUSY";
    case msg::STATE_IDLE: return "STATE_IDLE";
    case msg::STATE_STOPPING: return "STATE_STOPPING";
  }
  return nullptr;
}

json to_json(const msg::Observation& m) {
  return {{"household", m.household()},
          {"seq", m.seq()},
          {"split", enum_json(m.split())},
          {"day", m.day()},
          {"time_min", m.time_min()},
          {"object_id", m.object_id()},
          {"relation", enum_json(m.relation())},
          {"location_id", m.location_id()}};
}

json to_json(const msg::RobotObservation& m) {
  return {{"household", m.household()},
          {"seq", m.seq()},
          {"stamp_s", m.stamp_s()},
          {"object_id", m.object_id()},
          {"relation", enum_json(m.relation())},
          {"location_id", m.location_id()}};
}

json to_json(const msg::RobotClock& m) {
  return {{"stamp_s", m.stamp_s()}, {"last_seq", m.last_seq()}};
}

json to_json(const msg::SessionEvent& m) {
  return {{"household", m.household()},
          {"session", m.session()},
          {"kind", enum_json(m.kind())},
          {"split", m.split()},
          {"day", m.day()},
          {"first_time_min", m.first_time_min()},
          {"last_time_min", m.last_time_min()},
          {"seq", m.seq()},
          {"last_seq", m.last_seq()},
          {"n_items", m.n_items()},
          {"n_train_days", m.n_train_days()},
          {"n_test_days", m.n_test_days()}};
}

json to_json(const msg::NodeChange& m) {
  return {{"node", m.node()},
          {"old_parent", m.old_parent()},
          {"new_parent", m.new_parent()},
          {"change_type", m.change_type()}};
}

json to_json(const msg::GraphDelta& m) {
  return {{"household", m.household()},
          {"session", m.session()},
          {"split", m.split()},
          {"day", m.day()},
          {"tick", m.tick()},
          {"time_min", m.time_min()},
          {"seq", m.seq()},
          {"changes", array_of(m.changes())}};
}

json to_json(const msg::GraphState& m) {
  return {{"household", m.household()},
          {"session", m.session()},
          {"split", m.split()},
          {"day", m.day()},
          {"tick", m.tick()},
          {"time_min", m.time_min()},
          {"seq", m.seq()},
          {"parent", m.parent()},
          {"day_end", m.day_end()}};
}

json to_json(const msg::TrainingSample& m) {
  return {{"household", m.household()},
          {"session", m.session()},
          {"split", m.split()},
          {"day", m.day()},
          {"index_in_day", m.index_in_day()},
          {"seq", m.seq()},
          {"time_min", m.time_min()},
          {"before", m.before()},
          {"after", m.after()}};
}

json to_json(const msg::WeightedSample& m) {
  return {{"source_session", m.source_session()},
          {"day", m.day()},
          {"index_in_day", m.index_in_day()},
          {"weight", m.weight()},
          {"time_min", m.time_min()},
          {"before", m.before()},
          {"after", m.after()}};
}

json to_json(const msg::TrainingSet& m) {
  return {
      {"session", m.session()},          {"household", m.household()}, {"chunk", m.chunk()},
      {"n_chunks", m.n_chunks()},        {"n_samples", m.n_samples()}, {"n_replay", m.n_replay()},
      {"samples", array_of(m.samples())}};
}

json to_json(const msg::ModelSnapshot& m) {
  return {{"version", m.version()},
          {"session", m.session()},
          {"strategy", m.strategy()},
          {"n_nodes", m.n_nodes()},
          {"hidden", m.hidden()},
          {"parameters", m.parameters()},
          {"train_seconds", m.train_seconds()}};
}

json to_json(const msg::SampleFeature& m) {
  return {{"source_session", m.source_session()},
          {"day", m.day()},
          {"index_in_day", m.index_in_day()},
          {"feature", m.feature()}};
}

json to_json(const msg::SampleFeatures& m) {
  return {{"session", m.session()},
          {"chunk", m.chunk()},
          {"n_chunks", m.n_chunks()},
          {"n_features", m.n_features()},
          {"features", array_of(m.features())}};
}

json to_json(const msg::TrainingProgress& m) {
  return {{"session", m.session()},
          {"epoch", m.epoch()},
          {"n_epochs", m.n_epochs()},
          {"n_samples", m.n_samples()},
          {"loss", m.loss()},
          {"elapsed_seconds", m.elapsed_seconds()},
          {"eta_seconds", m.eta_seconds()},
          {"state", m.state()}};
}

json to_json(const msg::PredictionRequest& m) {
  return {{"household", m.household()},
          {"request_id", m.request_id()},
          {"time_min", m.time_min()},
          {"n_steps", m.n_steps()},
          {"parent", m.parent()}};
}

json to_json(const msg::ObjectRelocation& m) {
  return {{"node", m.node()},
          {"object_id", m.object_id()},
          {"from_node", m.from_node()},
          {"to_node", m.to_node()},
          {"probability", m.probability()},
          {"step", m.step()},
          {"minutes_ahead", m.minutes_ahead()}};
}

json to_json(const msg::RelocationPrediction& m) {
  return {{"household", m.household()},
          {"request_id", m.request_id()},
          {"split", m.split()},
          {"day", m.day()},
          {"tick", m.tick()},
          {"time_min", m.time_min()},
          {"model_version", m.model_version()},
          {"relocations", array_of(m.relocations())}};
}

json to_json(const msg::OutcomeCounts& m) {
  return {{"n_moved_correct", m.n_moved_correct()},
          {"n_moved_wrong", m.n_moved_wrong()},
          {"n_moved_missed", m.n_moved_missed()},
          {"n_unmoved_wrong", m.n_unmoved_wrong()},
          {"n_unmoved_correct", m.n_unmoved_correct()}};
}

json to_json(const msg::DayScore& m) {
  return {{"household", m.household()},
          {"session", m.session()},
          {"split", m.split()},
          {"day", m.day()},
          {"model_version", m.model_version()},
          {"n_ticks", m.n_ticks()},
          {"by_lookahead", array_of(m.by_lookahead())}};
}

json to_json(const msg::UnauthenticatedPeer& m) {
  return {{"participant", m.participant()},
          {"name", m.name()},
          {"role", m.role()},
          {"waiting_ms", m.waiting_ms()},
          {"topics", m.topics()}};
}

json to_json(const msg::ServiceStatus& m) {
  return {{"service", m.service()},
          {"state", enum_json(m.state())},
          {"uptime_ms", m.uptime_ms()},
          {"n_received", m.n_received()},
          {"n_published", m.n_published()},
          {"n_rejected", m.n_rejected()},
          {"detail", m.detail()},
          {"participant", m.participant()},
          {"unauthenticated_peers", array_of(m.unauthenticated_peers())}};
}

json to_json(const msg::Reject& m) {
  return {{"service", m.service()},
          {"topic", m.topic()},
          {"source", m.source()},
          {"reason", m.reason()},
          {"n_rejected", m.n_rejected()}};
}

json to_json(const msg::StreamPosition& m) {
  return {{"consumer", m.consumer()},
          {"run_id", m.run_id()},
          {"next_seq", m.next_seq()},
          {"session", m.session()},
          {"household", m.household()}};
}

}  // namespace streak::echo
