// SPDX-License-Identifier: Apache-2.0
// The topic table: every topic's name, type, QoS profile and the roles that write and read it,
// written down once. Services create readers and writers only from these definitions; kAllTopics
// lists them for what must cover every topic: the DDS Security permissions (streak-security),
// streak-echo's table and the test that holds the README's topic and QoS tables to this file.
#pragma once

#include <array>
#include <tuple>

#include <streak/msg/graphPubSubTypes.h>
#include <streak/msg/modelPubSubTypes.h>
#include <streak/msg/observationPubSubTypes.h>
#include <streak/msg/positionPubSubTypes.h>
#include <streak/msg/predictionPubSubTypes.h>
#include <streak/msg/samplePubSubTypes.h>
#include <streak/msg/scorePubSubTypes.h>
#include <streak/msg/sessionPubSubTypes.h>
#include <streak/msg/statusPubSubTypes.h>

#include "streak/dds/qos.hpp"
#include "streak/dds/roles.hpp"

namespace streak::dds {

// A topic: its DDS name, the fastddsgen type support (TypeSupportT::type is the data type), its
// QoS profile and who may write and read it (least privilege: exactly what the code does).
template <class TypeSupportT>
struct TopicDef {
  using TypeSupport = TypeSupportT;
  using Data = typename TypeSupportT::type;
  const char* name;
  QosProfile qos;
  const char* summary;
  RoleSet writers;
  RoleSet readers;
};

namespace topics {
using R = Role;
// The robot's input is kept for a restarted ingest (kRecentStream): what the robot sent while
// ingest was down comes with the history, and what ingest had logged already is left out.
inline constexpr TopicDef<msg::RobotObservationPubSubType> kRawObservations{
    .name = "streak/observations/raw",
    .qos = QosProfile::kRecentStream,
    .summary = "unvalidated observations from a robot, stamped by its clock",
    .writers = {R::kRobot},
    .readers = {R::kIngest, R::kEcho}};
// Loss-free like the observations it interleaves with (not kStatus's best effort): ingest closes a
// day when the clock passes its cut, so a dropped tick could leave a day open until the next one.
inline constexpr TopicDef<msg::RobotClockPubSubType> kClock{
    .name = "streak/clock",
    .qos = QosProfile::kRecentStream,
    .summary = "the robot's clock, between and before its observations",
    .writers = {R::kRobot},
    .readers = {R::kIngest, R::kEcho}};
inline constexpr TopicDef<msg::ObservationPubSubType> kObservations{
    .name = "streak/observations",
    .qos = QosProfile::kStream,
    .summary = "validated observations",
    .writers = {R::kIngest},
    .readers = {R::kGraph, R::kEcho}};
inline constexpr TopicDef<msg::SessionEventPubSubType> kSessionEvents{
    .name = "streak/session",
    .qos = QosProfile::kControl,
    .summary = "session and day boundaries in observation seqs",
    .writers = {R::kIngest},
    .readers = {R::kGraph, R::kEcho}};
inline constexpr TopicDef<msg::GraphDeltaPubSubType> kGraphDeltas{
    .name = "streak/graph/delta",
    .qos = QosProfile::kStream,
    .summary = "parent changes per dt tick",
    .writers = {R::kGraph},
    .readers = {R::kEcho}};
inline constexpr TopicDef<msg::GraphStatePubSubType> kGraphStates{
    .name = "streak/graph/state",
    .qos = QosProfile::kRecentStream,
    .summary = "graph state per dt tick",
    .writers = {R::kGraph},
    .readers = {R::kPredict, R::kEcho}};
inline constexpr TopicDef<msg::TrainingSamplePubSubType> kSamples{
    .name = "streak/samples",
    .qos = QosProfile::kDurableStream,
    .summary = "training and test samples (G_t-dt, G_t, t)",
    .writers = {R::kGraph},
    .readers = {R::kBuffer, R::kEcho}};
inline constexpr TopicDef<msg::SessionEventPubSubType> kSampleEvents{
    .name = "streak/samples/session",
    .qos = QosProfile::kControl,
    .summary = "session and day boundaries in sample seqs",
    .writers = {R::kGraph},
    .readers = {R::kBuffer, R::kEcho}};
// Where the graph service stands in ingest's stream: ingest resends from there after the graph
// restarted, and a restarted ingest resumes there.
inline constexpr TopicDef<msg::StreamPositionPubSubType> kGraphPosition{
    .name = "streak/graph/position",
    .qos = QosProfile::kLatest,
    .summary = "ingest seqs the graph service has processed and persisted",
    .writers = {R::kGraph},
    .readers = {R::kIngest, R::kEcho}};
// What the buffer has committed of the graph's sample stream: the graph service runs at most a
// window ahead of it, and after its own restart regenerates from there.
inline constexpr TopicDef<msg::StreamPositionPubSubType> kBufferPosition{
    .name = "streak/buffer/position",
    .qos = QosProfile::kLatest,
    .summary = "sample seqs the buffer has committed",
    .writers = {R::kBuffer},
    .readers = {R::kGraph, R::kEcho}};
// What the predictor has answered of the graph's state stream: the graph service runs at most a
// window ahead of it, and after its own restart regenerates the states from there.
inline constexpr TopicDef<msg::StreamPositionPubSubType> kPredictPosition{
    .name = "streak/predict/position",
    .qos = QosProfile::kLatest,
    .summary = "state seqs the predictor has answered",
    .writers = {R::kPredict},
    .readers = {R::kGraph, R::kEcho}};
inline constexpr TopicDef<msg::TrainingSetPubSubType> kTrainingSets{
    .name = "streak/buffer/training_set",
    .qos = QosProfile::kReplayable,
    .summary = "weighted training + replay set",
    .writers = {R::kBuffer},
    .readers = {R::kTrain, R::kEcho}};
// ingest reads it only to await the first model (--await-model).
inline constexpr TopicDef<msg::ModelSnapshotPubSubType> kModelSnapshots{
    .name = "streak/model/snapshot",
    .qos = QosProfile::kLatest,
    .summary = "newest model parameters",
    .writers = {R::kTrain},
    .readers = {R::kIngest, R::kPredict, R::kEcho}};
inline constexpr TopicDef<msg::SampleFeaturesPubSubType> kSampleFeatures{
    .name = "streak/model/features",
    .qos = QosProfile::kReplayable,
    .summary = "curation features of a training set",
    .writers = {R::kTrain},
    .readers = {R::kBuffer, R::kEcho}};
inline constexpr TopicDef<msg::TrainingProgressPubSubType> kTrainingProgress{
    .name = "streak/train/progress",
    .qos = QosProfile::kStatus,
    .summary = "epoch, loss, ETA",
    .writers = {R::kTrain},
    .readers = {R::kEcho}};
inline constexpr TopicDef<msg::PredictionRequestPubSubType> kPredictionRequests{
    .name = "streak/predict/request",
    .qos = QosProfile::kStream,
    .summary = "explicit prediction requests",
    .writers = {R::kRobot},
    .readers = {R::kPredict, R::kEcho}};
// Recent history: a reader matched a moment after a restarted predictor began answering still
// gets those answers.
inline constexpr TopicDef<msg::RelocationPredictionPubSubType> kPredictions{
    .name = "streak/predict/relocations",
    .qos = QosProfile::kRecentStream,
    .summary = "predicted relocations per state",
    .writers = {R::kPredict},
    .readers = {R::kRobot, R::kEcho}};
// Control: a consumer that joins late (a restarted watcher) still gets every closed day's score.
inline constexpr TopicDef<msg::DayScorePubSubType> kDayScores{
    .name = "streak/predict/scores",
    .qos = QosProfile::kControl,
    .summary = "online score of a closed day per model version",
    .writers = {R::kPredict},
    .readers = {R::kRobot, R::kEcho}};
// Written by every service's StatusReporter.
inline constexpr TopicDef<msg::ServiceStatusPubSubType> kStatus{
    .name = "streak/status",
    .qos = QosProfile::kStatus,
    .summary = "service heartbeat and counters",
    .writers = {R::kIngest, R::kGraph, R::kBuffer, R::kTrain, R::kPredict},
    .readers = {R::kEcho}};
inline constexpr TopicDef<msg::RejectPubSubType> kRejects{
    .name = "streak/rejects",
    .qos = QosProfile::kControl,
    .summary = "rejected input with the reason",
    .writers = {R::kIngest, R::kGraph, R::kBuffer, R::kTrain, R::kPredict},
    .readers = {R::kEcho}};
}  // namespace topics

// A topic's name and access, without its type: what the permissions generator needs.
struct TopicAccess {
  const char* name;
  RoleSet writers;
  RoleSet readers;
};

template <class TypeSupportT>
constexpr TopicAccess access_of(const TopicDef<TypeSupportT>& def) {
  return {def.name, def.writers, def.readers};
}

// Every topic, in the order above.
inline constexpr std::tuple kAllTopics{
    topics::kRawObservations,  topics::kClock,
    topics::kObservations,     topics::kSessionEvents,
    topics::kGraphDeltas,      topics::kGraphStates,
    topics::kSamples,          topics::kSampleEvents,
    topics::kGraphPosition,    topics::kBufferPosition,
    topics::kPredictPosition,  topics::kTrainingSets,
    topics::kModelSnapshots,   topics::kSampleFeatures,
    topics::kTrainingProgress, topics::kPredictionRequests,
    topics::kPredictions,      topics::kDayScores,
    topics::kStatus,           topics::kRejects,
};

// make(def...) over every topic of kAllTopics: each call site builds its own table from the one
// list, so a topic added above reaches all of them.
template <class Make>
constexpr auto from_all_topics(Make make) {
  return std::apply([&make](const auto&... def) { return make(def...); }, kAllTopics);
}

inline constexpr auto kTopicAccess = from_all_topics(
    [](const auto&... def) { return std::array<TopicAccess, sizeof...(def)>{access_of(def)...}; });

}  // namespace streak::dds
