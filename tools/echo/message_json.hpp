// SPDX-License-Identifier: Apache-2.0
// JSON views of every pipeline message (idl/*.idl), for streak-echo and tests: one object per
// message with the IDL field names as keys, sequences as arrays, enums as their IDL names
// ("SESSION_END"; an out-of-range value from the wire stays its number), octets and integers as
// numbers. One to_json overload per type; nested structs use their own overload.
#pragma once

#include <nlohmann/json.hpp>
#include <streak/msg/graph.h>
#include <streak/msg/model.h>
#include <streak/msg/observation.h>
#include <streak/msg/position.h>
#include <streak/msg/prediction.h>
#include <streak/msg/sample.h>
#include <streak/msg/score.h>
#include <streak/msg/session.h>
#include <streak/msg/status.h>

namespace streak::echo {

// The IDL names of the enums, or nullptr for a value outside the enum.
const char* enum_name(msg::Relation value);
const char* enum_name(msg::Split value);
const char* enum_name(msg::SessionEventKind value);
const char* enum_name(msg::ServiceState value);

nlohmann::json to_json(const msg::Observation& message);
nlohmann::json to_json(const msg::RobotObservation& message);
nlohmann::json to_json(const msg::RobotClock& message);
nlohmann::json to_json(const msg::SessionEvent& message);
nlohmann::json to_json(const msg::NodeChange& message);
nlohmann::json to_json(const msg::GraphDelta& message);
nlohmann::json to_json(const msg::GraphState& message);
nlohmann::json to_json(const msg::TrainingSample& message);
nlohmann::json to_json(const msg::WeightedSample& message);
nlohmann::json to_json(const msg::TrainingSet& message);
nlohmann::json to_json(const msg::ModelSnapshot& message);
nlohmann::json to_json(const msg::SampleFeature& message);
nlohmann::json to_json(const msg::SampleFeatures& message);
nlohmann::json to_json(const msg::TrainingProgress& message);
nlohmann::json to_json(const msg::PredictionRequest& message);
nlohmann::json to_json(const msg::ObjectRelocation& message);
nlohmann::json to_json(const msg::RelocationPrediction& message);
nlohmann::json to_json(const msg::OutcomeCounts& message);
nlohmann::json to_json(const msg::DayScore& message);
nlohmann::json to_json(const msg::UnauthenticatedPeer& message);
nlohmann::json to_json(const msg::ServiceStatus& message);
nlohmann::json to_json(const msg::Reject& message);
nlohmann::json to_json(const msg::StreamPosition& message);

}  // namespace streak::echo
