// SPDX-License-Identifier: Apache-2.0
// The topic table: every topic's name, type and QoS profile, written down once. Services create
// readers and writers only from these definitions; the README's topic table mirrors this file.
#pragma once

#include <streak/msg/graphPubSubTypes.h>
#include <streak/msg/modelPubSubTypes.h>
#include <streak/msg/observationPubSubTypes.h>
#include <streak/msg/predictionPubSubTypes.h>
#include <streak/msg/samplePubSubTypes.h>
#include <streak/msg/sessionPubSubTypes.h>
#include <streak/msg/statusPubSubTypes.h>

#include "streak/dds/qos.hpp"

namespace streak::dds {

// A topic: its DDS name, the fastddsgen type support (TypeSupportT::type is the data type) and
// its QoS profile.
template <class TypeSupportT>
struct TopicDef {
  using TypeSupport = TypeSupportT;
  using Data = typename TypeSupportT::type;
  const char* name;
  QosProfile qos;
  const char* summary;
};

namespace topics {
// robot -> ingest: unvalidated observations (live mode).
inline constexpr TopicDef<msg::ObservationPubSubType> kRawObservations{
    "streak/observations/raw", QosProfile::kStream, "unvalidated observations from a robot"};
// ingest -> graph
inline constexpr TopicDef<msg::ObservationPubSubType> kObservations{
    "streak/observations", QosProfile::kStream, "validated observations"};
inline constexpr TopicDef<msg::SessionEventPubSubType> kSessionEvents{
    "streak/session", QosProfile::kControl, "session and day boundaries in observation seqs"};
// graph -> buffer, predict, echo
inline constexpr TopicDef<msg::GraphDeltaPubSubType> kGraphDeltas{
    "streak/graph/delta", QosProfile::kStream, "parent changes per dt tick"};
inline constexpr TopicDef<msg::GraphStatePubSubType> kGraphStates{
    "streak/graph/state", QosProfile::kStream, "graph state per dt tick"};
inline constexpr TopicDef<msg::TrainingSamplePubSubType> kSamples{
    "streak/samples", QosProfile::kDurableStream, "training and test samples (G_t-dt, G_t, t)"};
inline constexpr TopicDef<msg::SessionEventPubSubType> kSampleEvents{
    "streak/samples/session", QosProfile::kControl, "session and day boundaries in sample seqs"};
// buffer -> train
inline constexpr TopicDef<msg::TrainingSetPubSubType> kTrainingSets{
    "streak/buffer/training_set", QosProfile::kReplayable, "weighted training + replay set"};
// train -> buffer, predict
inline constexpr TopicDef<msg::ModelSnapshotPubSubType> kModelSnapshots{
    "streak/model/snapshot", QosProfile::kLatest, "newest model parameters"};
inline constexpr TopicDef<msg::SampleFeaturesPubSubType> kSampleFeatures{
    "streak/model/features", QosProfile::kReplayable, "curation features of a training set"};
inline constexpr TopicDef<msg::TrainingProgressPubSubType> kTrainingProgress{
    "streak/train/progress", QosProfile::kStatus, "epoch, loss, ETA"};
// predict <-> robot
inline constexpr TopicDef<msg::PredictionRequestPubSubType> kPredictionRequests{
    "streak/predict/request", QosProfile::kStream, "explicit prediction requests"};
inline constexpr TopicDef<msg::RelocationPredictionPubSubType> kPredictions{
    "streak/predict/relocations", QosProfile::kStream, "predicted relocations per state"};
// every service
inline constexpr TopicDef<msg::ServiceStatusPubSubType> kStatus{
    "streak/status", QosProfile::kStatus, "service heartbeat and counters"};
inline constexpr TopicDef<msg::RejectPubSubType> kRejects{"streak/rejects", QosProfile::kControl,
                                                          "rejected input with the reason"};
}  // namespace topics

}  // namespace streak::dds
