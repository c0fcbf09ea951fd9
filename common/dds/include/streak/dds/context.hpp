// SPDX-License-Identifier: Apache-2.0
// ServiceContext: the DomainParticipant (with its transport), one Publisher and one Subscriber,
// and the topics created on it. Several services may share one context (one process, one
// participant), like ROS 2 components; each owns its readers and writers.
#pragma once

#include <chrono>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <fastdds/rtps/common/Locator.h>

#include "streak/core/result.hpp"
#include "streak/dds/naming.hpp"
#include "streak/dds/security.hpp"
#include "streak/dds/topics.hpp"

namespace streak::dds {
namespace detail {
class PeerRoles;
}

enum class Transport {
  kDefault,   // Fast DDS builtin transports (UDPv4 on every interface + SHM), or the XML profile
  kLoopback,  // UDPv4 on 127.0.0.1 only, unicast discovery to localhost: hermetic tests
  kShm,       // shared memory plus UDP loopback for discovery: processes on one host
  kUdp,       // UDPv4 on every interface, no shared memory: hosts, or network namespaces of one
              // host (which shared memory would cross, bypassing the network)
};

struct DdsConfig {
  int domain_id = 0;  // 0..232
  Transport transport = Transport::kDefault;
  std::string profile_file;         // Fast DDS XML profiles; empty: FASTRTPS_DEFAULT_PROFILES_FILE
  std::string participant_profile;  // profile name inside profile_file; empty: defaults
  std::string participant_name = "streak";
  Naming naming = Naming::kPlain;  // the topic and type names on the wire (naming.hpp)
  SecurityConfig security;         // DDS Security identity; off by default
  // Unicast discovery to these "host[:port]" (an IPv4 address or a name resolved now; no port:
  // the well-known ports of the first participants on that host), added to the initial peers.
  // A name that does not resolve yet is left out with a warning (a peer that starts later
  // reaches this participant if it lists it); a malformed entry is an error.
  std::vector<std::string> peers;
  // "host[:port]" (port 11811 by default) of a Fast DDS Discovery Server with server id 0, as
  // started by `fast-discovery-server -i 0`: set, the participant is its client.
  std::string discovery_server;
};

Result<Transport> parse_transport(const std::string& text);

// "a, b:7412" -> {"a", "b:7412"}: the comma-separated lists of --peers and STREAK_PEERS.
std::vector<std::string> split_list(const std::string& text);

// An UDPv4 locator of "host[:port]" (port 0 when not given), or why it is not one: kValidation
// for a name that does not resolve now, kConfig for a malformed entry.
Result<eprosima::fastrtps::rtps::Locator_t> udp_locator(const std::string& host_port);

// Why a received sample is taken or dropped (ServiceContext::check_writer).
enum class WriterCheck { kAllowed, kRoleMayNotWrite, kOtherHousehold };

class ServiceContext {
 public:
  static Result<std::unique_ptr<ServiceContext>> create(const DdsConfig& config);
  ~ServiceContext();
  ServiceContext(const ServiceContext&) = delete;
  ServiceContext& operator=(const ServiceContext&) = delete;

  // The topic of a definition, registering its type and creating it on first use, under the
  // names of the participant's naming mode (dds_topic_name, dds_type_name).
  template <class T>
  Result<eprosima::fastdds::dds::Topic*> topic(const TopicDef<T>& def) {
    return topic_of(def.name, [] { return eprosima::fastdds::dds::TypeSupport(new T()); });
  }

  eprosima::fastdds::dds::Publisher* publisher() { return publisher_; }
  eprosima::fastdds::dds::Subscriber* subscriber() { return subscriber_; }
  eprosima::fastdds::dds::DomainParticipant* participant() { return participant_; }
  int domain_id() const { return config_.domain_id; }
  const SecurityConfig& security() const { return config_.security; }
  Naming naming() const { return config_.naming; }

  // Whether the writer of a received sample (SampleInfo::publication_handle) may write it, on a
  // topic written by `writers`, for `household` (null: the sample names none): always when
  // unsecured; with DDS Security, when it is one of ours, or its participant's certificate names
  // one of those roles (OU=ROLE) and either no households (L=...) or that one.
  WriterCheck check_writer(const eprosima::fastrtps::rtps::InstanceHandle_t& publication,
                           RoleSet writers, const std::string* household) const;

  // With DDS Security: the participants that announce an identity (a certificate subject of a
  // role, hashing to their GUID prefix) and have been neither authenticated nor refused for at
  // least `at_least`; nothing flows between them and this participant. Fast DDS 2.9 does not
  // retry such a handshake: the pair stays cut until one side is a new participant. Empty when
  // unsecured.
  struct UnauthenticatedPeer {
    std::string participant;  // GUID prefix, as Fast DDS prints it
    std::string name;         // as announced
    Role role;                // of the subject it announces
    std::chrono::milliseconds waiting;
    std::vector<std::string> topics;  // this participant's topics that role writes or reads
  };
  std::vector<UnauthenticatedPeer> unauthenticated_peers(std::chrono::milliseconds at_least) const;

  // This participant's GUID prefix, as Fast DDS prints it.
  std::string participant_key() const;

 private:
  explicit ServiceContext(const DdsConfig& config);
  Result<eprosima::fastdds::dds::Topic*> topic_of(
      const char* name, eprosima::fastdds::dds::TypeSupport (*make_type)());

  DdsConfig config_;
  std::unique_ptr<detail::PeerRoles> peer_roles_;  // with DDS Security; outlives participant_
  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
  eprosima::fastdds::dds::Publisher* publisher_ = nullptr;
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
  mutable std::mutex topics_mutex_;
  std::map<std::string, eprosima::fastdds::dds::Topic*> topics_;
};

}  // namespace streak::dds
