// SPDX-License-Identifier: Apache-2.0
// The Cyclone DDS client (see cyclone_client.hpp), on Cyclone's C API and idlc's C types.
#include "cyclone_client.hpp"

#include <algorithm>
#include <chrono>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <dds/dds.h>
#include <dds/version.h>
#include <fmt/format.h>
#include <graph.h>
#include <prediction.h>

namespace streak::cyclone {
namespace {

// The topic table's names (common/dds/include/streak/dds/topics.hpp, which needs Fast DDS): the
// test against the services fails if they ever differ.
constexpr const char* kGraphStates = "streak/graph/state";
constexpr const char* kPredictions = "streak/predict/relocations";
constexpr const char* kPredictionRequests = "streak/predict/request";

constexpr std::uint32_t kMaxLookahead = 12;  // n_steps 1..12, as streak-predict checks
constexpr std::uint32_t kTakeBatch = 64;

// idlc's descriptor under the type name of the naming mode. In ROS 2 mode without idlc's XTypes
// type information, which names the IDL type: a ROS 2 participant announces none either (and
// DDS then matches by type name, as Fast DDS 2.9 always does).
struct NamedType {
  std::string name;
  dds_topic_descriptor_t descriptor;

  NamedType(const dds_topic_descriptor_t& idl, dds::Naming naming)
      : name(dds::dds_type_name(idl.m_typename, naming)),
        descriptor{idl.m_size,
                   idl.m_align,
                   naming == dds::Naming::kPlain ? idl.m_flagset
                                                 : idl.m_flagset & ~DDS_TOPIC_XTYPES_METADATA,
                   idl.m_nkeys,
                   name.c_str(),
                   idl.m_keys,
                   idl.m_nops,
                   idl.m_ops,
                   idl.m_meta,
                   naming == dds::Naming::kPlain ? idl.type_information : dds_type_meta_ser{},
                   naming == dds::Naming::kPlain ? idl.type_mapping : dds_type_meta_ser{},
                   idl.restrict_data_representation} {}
  NamedType(const NamedType&) = delete;
  NamedType& operator=(const NamedType&) = delete;
};

Error dds_error(dds_return_t code, const std::string& what) {
  return make_error(ErrorCode::kDds, "cyclone: cannot {}: {}", what, dds_strretcode(code));
}

// The QoS of the services' writers and readers of these topics (common/dds/src/qos.cpp): the
// states and predictions are RELIABLE, TRANSIENT_LOCAL (recent stream): this reader also gets
// what was written before it matched; the requests RELIABLE, VOLATILE, KEEP_ALL (stream).
dds_qos_t* topic_qos(bool transient_local) {
  dds_qos_t* qos = dds_create_qos();
  dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
  dds_qset_durability(qos,
                      transient_local ? DDS_DURABILITY_TRANSIENT_LOCAL : DDS_DURABILITY_VOLATILE);
  dds_qset_history(qos, DDS_HISTORY_KEEP_ALL, 0);
  return qos;
}

class Client {
 public:
  Client(const ClientOptions& options, std::ostream& log)
      : options_(options),
        log_(log),
        state_type_(streak_msg_GraphState_desc, options.naming),
        prediction_type_(streak_msg_RelocationPrediction_desc, options.naming),
        request_type_(streak_msg_PredictionRequest_desc, options.naming) {}
  ~Client() {
    if (participant_ > 0) dds_delete(participant_);
  }
  Client(const Client&) = delete;
  Client& operator=(const Client&) = delete;

  Status open();
  Result<ClientReport> run();

 private:
  Result<dds_entity_t> endpoint(const NamedType& type, const char* table_name, bool writer);
  void take_states();
  void take_predictions();
  Status send_request();
  std::string missing() const;
  std::optional<std::string> invalid_relocation(const streak_msg_ObjectRelocation& move) const;
  bool done() const {
    return report_.n_answers > 0 && report_.n_states >= options_.n_states &&
           report_.n_predictions >= options_.n_predictions &&
           report_.n_relocations >= options_.n_relocations;
  }

  ClientOptions options_;
  std::ostream& log_;
  NamedType state_type_;
  NamedType prediction_type_;
  NamedType request_type_;
  dds_entity_t participant_ = 0;
  dds_entity_t states_ = 0;
  dds_entity_t predictions_ = 0;
  dds_entity_t requests_ = 0;
  dds_entity_t waitset_ = 0;
  ClientReport report_;
  std::set<std::string> households_;
  // The newest state of the household asked about, for the request.
  std::string household_;
  std::uint64_t state_seq_ = 0;
  double state_time_min_ = 0.0;
  std::vector<std::int16_t> state_parent_;
  std::uint32_t n_nodes_ = 0;       // N, the length of every state's parent vector
  std::uint32_t newest_model_ = 0;  // of the tick predictions so far
  bool requested_ = false;
  std::optional<std::string> invalid_;  // the first relocation that cannot be
};

Result<dds_entity_t> Client::endpoint(const NamedType& type, const char* table_name, bool writer) {
  const std::string topic_name = dds::dds_topic_name(table_name, options_.naming);
  const dds_entity_t topic =
      dds_create_topic(participant_, &type.descriptor, topic_name.c_str(), nullptr, nullptr);
  if (topic < 0) return dds_error(topic, fmt::format("create topic {}", topic_name));
  dds_qos_t* qos = topic_qos(!writer);
  const dds_entity_t entity = writer ? dds_create_writer(participant_, topic, qos, nullptr)
                                     : dds_create_reader(participant_, topic, qos, nullptr);
  dds_delete_qos(qos);
  if (entity < 0) {
    return dds_error(entity,
                     fmt::format("create a {} on {}", writer ? "writer" : "reader", topic_name));
  }
  log_ << fmt::format("cyclone-client: {} {} ({})\n", writer ? "writing" : "reading", topic_name,
                      type.name);
  return entity;
}

Status Client::open() {
  if (options_.domain_id < 0 || options_.domain_id > 232) {
    return make_error(ErrorCode::kConfig, "domain id {} out of range 0..232", options_.domain_id);
  }
  if (options_.request_id == 0) {
    return make_error(ErrorCode::kConfig, "request id 0 is the predictor's, give 1 or more");
  }
  if (options_.n_steps < 1 || options_.n_steps > kMaxLookahead) {
    return make_error(ErrorCode::kConfig, "n_steps {} outside 1..{}", options_.n_steps,
                      kMaxLookahead);
  }
  participant_ =
      dds_create_participant(static_cast<dds_domainid_t>(options_.domain_id), nullptr, nullptr);
  if (participant_ < 0) return dds_error(participant_, "create a participant");
  log_ << fmt::format("cyclone-client: Cyclone DDS {}, domain {}, naming {}\n", DDS_VERSION,
                      options_.domain_id, dds::naming_name(options_.naming));
  auto states = endpoint(state_type_, kGraphStates, false);
  if (!states) return states.error();
  states_ = *states;
  auto predictions = endpoint(prediction_type_, kPredictions, false);
  if (!predictions) return predictions.error();
  predictions_ = *predictions;
  auto requests = endpoint(request_type_, kPredictionRequests, true);
  if (!requests) return requests.error();
  requests_ = *requests;
  waitset_ = dds_create_waitset(participant_);
  if (waitset_ < 0) return dds_error(waitset_, "create a waitset");
  for (const dds_entity_t reader : {states_, predictions_}) {
    const dds_entity_t condition = dds_create_readcondition(reader, DDS_ANY_STATE);
    if (condition < 0) return dds_error(condition, "create a read condition");
    if (const dds_return_t rc = dds_waitset_attach(waitset_, condition, reader); rc < 0) {
      return dds_error(rc, "attach a read condition");
    }
  }
  // The request writer wakes the loop when it matches the predictor's reader.
  if (const dds_return_t rc = dds_set_status_mask(requests_, DDS_PUBLICATION_MATCHED_STATUS);
      rc < 0) {
    return dds_error(rc, "watch the request writer's matches");
  }
  if (const dds_return_t rc = dds_waitset_attach(waitset_, requests_, requests_); rc < 0) {
    return dds_error(rc, "attach the request writer");
  }
  return ok_status();
}

void Client::take_states() {
  void* samples[kTakeBatch] = {};
  dds_sample_info_t infos[kTakeBatch];
  const dds_return_t n = dds_take(states_, samples, infos, kTakeBatch, kTakeBatch);
  for (dds_return_t i = 0; i < n; ++i) {
    if (!infos[i].valid_data) continue;
    const auto* state = static_cast<const streak_msg_GraphState*>(samples[i]);
    ++report_.n_states;
    n_nodes_ = state->parent._length;
    households_.insert(state->household);
    if (household_.empty()) {
      household_ = options_.household.empty() ? state->household : options_.household;
    }
    if (household_ == state->household && state->parent._length > 0) {
      state_seq_ = state->seq;
      state_time_min_ = state->time_min;
      state_parent_.assign(state->parent._buffer, state->parent._buffer + state->parent._length);
    }
  }
  if (n > 0) dds_return_loan(states_, samples, n);
}

void Client::take_predictions() {
  void* samples[kTakeBatch] = {};
  dds_sample_info_t infos[kTakeBatch];
  const dds_return_t n = dds_take(predictions_, samples, infos, kTakeBatch, kTakeBatch);
  for (dds_return_t i = 0; i < n; ++i) {
    if (!infos[i].valid_data) continue;
    const auto* prediction = static_cast<const streak_msg_RelocationPrediction*>(samples[i]);
    for (std::uint32_t r = 0; r < prediction->relocations._length && !invalid_; ++r) {
      invalid_ = invalid_relocation(prediction->relocations._buffer[r]);
    }
    if (prediction->request_id == 0) {
      ++report_.n_predictions;
      newest_model_ = std::max(newest_model_, prediction->model_version);
      report_.n_relocations += prediction->relocations._length;
      continue;
    }
    if (prediction->request_id != options_.request_id) {
      ++report_.n_others;
      continue;
    }
    ++report_.n_answers;
    log_ << fmt::format(
        "cyclone-client: answer to request {}: household {}, time {:g} min, model v{}, {} "
        "relocations\n",
        prediction->request_id, prediction->household, prediction->time_min,
        prediction->model_version, prediction->relocations._length);
    for (std::uint32_t r = 0; r < prediction->relocations._length; ++r) {
      const streak_msg_ObjectRelocation& move = prediction->relocations._buffer[r];
      log_ << fmt::format("cyclone-client:   object {} (node {}) {} -> {}, p {:.2f}, in {:g} min\n",
                          move.object_id, move.node, move.from_node, move.to_node, move.probability,
                          move.minutes_ahead);
    }
  }
  if (n > 0) dds_return_loan(predictions_, samples, n);
}

// Why a relocation cannot be what streak-predict wrote (so its bytes were read at the wrong
// places), or nothing.
std::optional<std::string> Client::invalid_relocation(
    const streak_msg_ObjectRelocation& move) const {
  const auto node_ok = [this](std::int32_t node) {
    return node >= 0 && (n_nodes_ == 0 || node < static_cast<std::int32_t>(n_nodes_));
  };
  if (!node_ok(move.node) || !node_ok(move.from_node) || !node_ok(move.to_node)) {
    return fmt::format("node {} from {} to {} outside the states' {} nodes", move.node,
                       move.from_node, move.to_node, n_nodes_);
  }
  if (!(move.probability >= 0.0F && move.probability <= 1.0F)) {
    return fmt::format("probability {}", move.probability);
  }
  if (move.step >= kMaxLookahead || !(move.minutes_ahead > 0.0F)) {
    return fmt::format("step {}, {} minutes ahead", move.step, move.minutes_ahead);
  }
  return std::nullopt;
}

// Once a state of the household is in and the predictor's request reader is matched: a request
// written before the match would be lost (the requests are VOLATILE).
Status Client::send_request() {
  // Read first, whatever follows: reading resets the status that wakes the waitset.
  dds_publication_matched_status_t matched{};
  if (const dds_return_t rc = dds_get_publication_matched_status(requests_, &matched); rc < 0) {
    return dds_error(rc, "read the request writer's matches");
  }
  if (requested_ || state_parent_.empty() || matched.current_count == 0 ||
      newest_model_ < options_.request_after_model) {
    return ok_status();
  }
  streak_msg_PredictionRequest request{};
  request.household = household_.data();
  request.request_id = options_.request_id;
  request.time_min = state_time_min_;
  request.n_steps = options_.n_steps;
  request.parent._maximum = static_cast<std::uint32_t>(state_parent_.size());
  request.parent._length = static_cast<std::uint32_t>(state_parent_.size());
  request.parent._buffer = state_parent_.data();
  request.parent._release = false;
  if (const dds_return_t rc = dds_write(requests_, &request); rc < 0) {
    return dds_error(rc, "write the prediction request");
  }
  requested_ = true;
  log_ << fmt::format(
      "cyclone-client: request {} for {} at {:g} min, {} steps, {} nodes (graph state seq {})\n",
      options_.request_id, household_, state_time_min_, options_.n_steps, state_parent_.size(),
      state_seq_);
  return ok_status();
}

std::string Client::missing() const {
  std::vector<std::string> parts;
  if (report_.n_states < options_.n_states) {
    parts.push_back(fmt::format("graph states ({} of {})", report_.n_states, options_.n_states));
  }
  if (report_.n_predictions < options_.n_predictions) {
    parts.push_back(
        fmt::format("tick predictions ({} of {})", report_.n_predictions, options_.n_predictions));
  }
  if (report_.n_relocations < options_.n_relocations) {
    parts.push_back(fmt::format("relocations in them ({} of {})", report_.n_relocations,
                                options_.n_relocations));
  }
  if (!requested_) {
    parts.push_back(
        state_parent_.empty() ? "a state to ask about, so no request"
        : newest_model_ < options_.request_after_model
            ? fmt::format("a prediction of model v{}, so no request", options_.request_after_model)
            : "the predictor's request reader, so no request");
  } else if (report_.n_answers == 0) {
    parts.push_back(fmt::format("the answer to request {}", options_.request_id));
  }
  return fmt::format("{}", fmt::join(parts, ", "));
}

Result<ClientReport> Client::run() {
  const auto deadline = std::chrono::steady_clock::now() +
                        std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                            std::chrono::duration<double>(options_.timeout_s));
  while (!done()) {
    if (std::chrono::steady_clock::now() >= deadline) {
      return make_error(ErrorCode::kState, "cyclone-client: no {} within {:g} s", missing(),
                        options_.timeout_s);
    }
    const dds_return_t woken = dds_waitset_wait(waitset_, nullptr, 0, DDS_MSECS(200));
    if (woken < 0) return dds_error(woken, "wait");
    take_states();
    take_predictions();
    if (invalid_) {
      return make_error(ErrorCode::kValidation, "cyclone-client: a relocation cannot be: {}",
                        *invalid_);
    }
    if (auto sent = send_request(); !sent) return sent.error();
  }
  log_ << fmt::format(
      "cyclone-client: received {} graph states (households {}), {} tick predictions with {} "
      "relocations, {} answer to request {}\n",
      report_.n_states, fmt::join(households_, ", "), report_.n_predictions, report_.n_relocations,
      report_.n_answers, options_.request_id);
  return report_;
}

}  // namespace

Result<ClientReport> run_client(const ClientOptions& options, std::ostream& log) {
  Client client(options, log);
  if (auto opened = client.open(); !opened) return opened.error();
  return client.run();
}

}  // namespace streak::cyclone
