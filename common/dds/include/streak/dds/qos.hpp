// SPDX-License-Identifier: Apache-2.0
// The seven QoS profiles of the pipeline. Every topic names one in topics.hpp; readers and writers
// always get their QoS from here (Fast DDS defaults differ between readers and writers).
#pragma once

#include <string>

#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>

namespace streak::dds {

enum class QosProfile {
  // Loss-free data streams (observations, samples, states, predictions): RELIABLE, VOLATILE,
  // KEEP_ALL bounded to kStreamDepth samples (a full writer blocks until readers acknowledge),
  // heartbeat 100 ms (the 3 s default collapses throughput).
  kStream,
  // Streams a restarted consumer must get again (training samples): RELIABLE, TRANSIENT_LOCAL,
  // KEEP_LAST kDurableDepth, heartbeat 100 ms. The writer stays within a window of the
  // consumer's committed position (kBufferPosition), so whatever it has not committed is there.
  kDurableStream,
  // Streams a restarted consumer catches up on (graph states, predictions): RELIABLE,
  // TRANSIENT_LOCAL,
  // KEEP_ALL bounded to kRecentDepth; a full writer blocks until the oldest is acknowledged,
  // and the newest kRecentDepth acknowledged ones stay for a consumer that comes back.
  kRecentStream,
  // Session control and rejects: RELIABLE, TRANSIENT_LOCAL, KEEP_ALL bounded to kControlDepth, so
  // a late joiner (an operator's echo) sees what happened.
  kControl,
  // Model snapshots: RELIABLE, TRANSIENT_LOCAL, KEEP_LAST 8 (kModelDepth in qos.cpp); a late
  // joiner gets the newest at once, a predictor behind a lossy link every session's model.
  kLatest,
  // Chunked sets a restarted consumer must be able to fetch again (training sets):
  // RELIABLE, TRANSIENT_LOCAL, KEEP_LAST kReplayDepth.
  kReplayable,
  // Heartbeats and progress: BEST_EFFORT, VOLATILE, KEEP_LAST 16.
  kStatus,
};

inline constexpr int kStreamDepth = 1000;
inline constexpr int kDurableDepth = 65536;
inline constexpr int kRecentDepth = 10000;
inline constexpr int kControlDepth = 10000;
inline constexpr int kReplayDepth = 512;
inline constexpr int kStatusDepth = 16;

eprosima::fastdds::dds::DataWriterQos writer_qos(QosProfile profile);
eprosima::fastdds::dds::DataReaderQos reader_qos(QosProfile profile);

// One line per profile, made from its policies, for streak-echo --list.
std::string describe(QosProfile profile);
// The profile's name in the README and streak-echo --list: "stream", "durable-stream",
// "control", "latest", "replayable", "status".
const char* profile_name(QosProfile profile);

}  // namespace streak::dds
