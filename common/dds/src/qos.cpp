// SPDX-License-Identifier: Apache-2.0
// QoS profile definitions (see qos.hpp for the why of each).
#include "streak/dds/qos.hpp"

#include <cstdint>

#include <fmt/format.h>

namespace streak::dds {
namespace fdds = eprosima::fastdds::dds;
namespace {

// Model snapshots (kLatest): a late joiner gets the newest at once (after the few before it), and
// a predictor behind a lossy link still gets every session's model; with KEEP_LAST 1 the next
// version replaced one not yet delivered, and the predictor never got it.
constexpr int kModelDepth = 8;
// How often a RELIABLE writer announces what it has (repairs after a loss start from it).
constexpr std::uint32_t kHeartbeatPeriodMs = 100;

struct Policies {
  fdds::ReliabilityQosPolicyKind reliability;
  fdds::DurabilityQosPolicyKind durability;
  fdds::HistoryQosPolicyKind history;
  int depth;
};

Policies policies_of(QosProfile profile) {
  switch (profile) {
    case QosProfile::kStream:
      return {fdds::RELIABLE_RELIABILITY_QOS, fdds::VOLATILE_DURABILITY_QOS,
              fdds::KEEP_ALL_HISTORY_QOS, kStreamDepth};
    case QosProfile::kDurableStream:
      return {fdds::RELIABLE_RELIABILITY_QOS, fdds::TRANSIENT_LOCAL_DURABILITY_QOS,
              fdds::KEEP_LAST_HISTORY_QOS, kDurableDepth};
    case QosProfile::kRecentStream:
      return {fdds::RELIABLE_RELIABILITY_QOS, fdds::TRANSIENT_LOCAL_DURABILITY_QOS,
              fdds::KEEP_ALL_HISTORY_QOS, kRecentDepth};
    case QosProfile::kControl:
      return {fdds::RELIABLE_RELIABILITY_QOS, fdds::TRANSIENT_LOCAL_DURABILITY_QOS,
              fdds::KEEP_ALL_HISTORY_QOS, kControlDepth};
    case QosProfile::kLatest:
      return {fdds::RELIABLE_RELIABILITY_QOS, fdds::TRANSIENT_LOCAL_DURABILITY_QOS,
              fdds::KEEP_LAST_HISTORY_QOS, kModelDepth};
    case QosProfile::kReplayable:
      return {fdds::RELIABLE_RELIABILITY_QOS, fdds::TRANSIENT_LOCAL_DURABILITY_QOS,
              fdds::KEEP_LAST_HISTORY_QOS, kReplayDepth};
    case QosProfile::kStatus:
      return {fdds::BEST_EFFORT_RELIABILITY_QOS, fdds::VOLATILE_DURABILITY_QOS,
              fdds::KEEP_LAST_HISTORY_QOS, kStatusDepth};
  }
  return {fdds::RELIABLE_RELIABILITY_QOS, fdds::VOLATILE_DURABILITY_QOS, fdds::KEEP_ALL_HISTORY_QOS,
          kStreamDepth};
}

template <class Qos>
void apply_common(Qos& qos, const Policies& p) {
  qos.reliability().kind = p.reliability;
  qos.durability().kind = p.durability;
  qos.history().kind = p.history;
  qos.history().depth = p.depth;
  qos.resource_limits().max_instances = 1;
  qos.resource_limits().max_samples_per_instance = p.depth;
  qos.resource_limits().max_samples = p.depth;
  // Data sharing leaves segments in /dev/shm when a process is killed and gains nothing at our
  // message sizes; the SHM transport (deploy profiles) still applies between processes.
  qos.data_sharing().off();
}

}  // namespace

fdds::DataWriterQos writer_qos(QosProfile profile) {
  const Policies p = policies_of(profile);
  fdds::DataWriterQos qos = fdds::DATAWRITER_QOS_DEFAULT;
  apply_common(qos, p);
  qos.reliable_writer_qos().times.heartbeatPeriod =
      eprosima::fastrtps::Duration_t(0, kHeartbeatPeriodMs * 1'000'000);
  // A full KEEP_ALL history blocks write(); Writer::write retries, so this bounds one attempt.
  qos.reliability().max_blocking_time = eprosima::fastrtps::Duration_t(1, 0);
  return qos;
}

fdds::DataReaderQos reader_qos(QosProfile profile) {
  const Policies p = policies_of(profile);
  fdds::DataReaderQos qos = fdds::DATAREADER_QOS_DEFAULT;
  apply_common(qos, p);
  return qos;
}

std::string describe(QosProfile profile) {
  // From the policies themselves, so the text cannot drift from what readers and writers get.
  const Policies p = policies_of(profile);
  const bool reliable = p.reliability == fdds::RELIABLE_RELIABILITY_QOS;
  return fmt::format(
      "{}, {}, {}{}", reliable ? "RELIABLE" : "BEST_EFFORT",
      p.durability == fdds::TRANSIENT_LOCAL_DURABILITY_QOS ? "TRANSIENT_LOCAL" : "VOLATILE",
      p.history == fdds::KEEP_ALL_HISTORY_QOS ? fmt::format("KEEP_ALL (max {} samples)", p.depth)
                                              : fmt::format("KEEP_LAST {}", p.depth),
      reliable ? fmt::format(", heartbeat {} ms", kHeartbeatPeriodMs) : "");
}

const char* profile_name(QosProfile profile) {
  switch (profile) {
    case QosProfile::kStream: return "stream";
    case QosProfile::kDurableStream: return "durable-stream";
    case QosProfile::kRecentStream: return "recent-stream";
    case QosProfile::kControl: return "control";
    case QosProfile::kLatest: return "latest";
    case QosProfile::kReplayable: return "replayable";
    case QosProfile::kStatus: return "status";
  }
  return "?";
}

}  // namespace streak::dds
