// SPDX-License-Identifier: Apache-2.0
// A client of the pipeline on Eclipse Cyclone DDS, from the project's IDL compiled by Cyclone's
// idlc: it reads streak/graph/state and streak/predict/relocations, and once it has a household's
// graph state it asks streak-predict for a rollout of that state (streak/predict/request) and
// waits for the answer carrying its request id. Nothing of Fast DDS is linked in: what it gets
// went over RTPS between two vendors' implementations.
#pragma once

#include <cstdint>
#include <ostream>
#include <string>

#include "streak/core/result.hpp"
#include "streak/dds/naming.hpp"

namespace streak::cyclone {

struct ClientOptions {
  int domain_id = 0;                         // 0..232; the transport comes from CYCLONEDDS_URI
  dds::Naming naming = dds::Naming::kPlain;  // the services' --naming
  std::string household;                     // whose state to ask about; empty: the first seen
  std::uint64_t request_id = 1;              // 1.. (0 is the predictor's tick predictions)
  std::uint32_t n_steps = 3;                 // rollout steps, 1..12
  std::uint32_t request_after_model = 0;     // ask once a tick prediction of this model came
  std::uint32_t n_states = 1;                // graph states to receive at least
  std::uint32_t n_predictions = 1;           // tick predictions to receive at least
  std::uint32_t n_relocations = 0;           // relocations in them to receive at least
  double timeout_s = 120.0;                  // for all of it
};

// What the client received.
struct ClientReport {
  std::uint64_t n_states = 0;
  std::uint64_t n_predictions = 0;  // tick predictions (request id 0)
  std::uint64_t n_relocations = 0;  // in the tick predictions, each checked (invalid_relocation)
  std::uint64_t n_answers = 0;      // with the client's request id
  std::uint64_t n_others = 0;       // answers to other clients' requests
};

// Runs the client, writing what it does to `log`. kConfig for bad options, kDds when Cyclone
// cannot create an entity, kValidation for a relocation that cannot be (a node outside the
// states' N, a probability outside 0..1, a step past 12: bytes read at the wrong places), kState
// (naming what is missing) when the timeout passes first.
Result<ClientReport> run_client(const ClientOptions& options, std::ostream& log);

}  // namespace streak::cyclone
