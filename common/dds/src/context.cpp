// SPDX-License-Identifier: Apache-2.0
// Participant creation with the chosen transport, and the topic cache.
#include "streak/dds/context.hpp"

#include <algorithm>
#include <charconv>
#include <cstdlib>
#include <sstream>

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/rtps/attributes/ServerAttributes.h>
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastdds/rtps/transport/shared_mem/SharedMemTransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>
#include <spdlog/spdlog.h>

#include "detail/peer_roles.hpp"

namespace streak::dds {
namespace fdds = eprosima::fastdds::dds;
namespace {

namespace rtps = eprosima::fastrtps::rtps;

// Participants per host that unicast discovery probes on loopback (Fast DDS default: 4). Tests
// and the all-in-one runner put several participants on one host.
constexpr std::uint32_t kLoopbackPeerRange = 32;
// Participants per peer host probed when a peer is given without a port (the launcher's five
// services and a watcher or two fit on one host).
constexpr std::uint32_t kHostPeerRange = 8;
constexpr std::uint16_t kDiscoveryServerPort = eprosima::fastdds::rtps::DEFAULT_ROS2_SERVER_PORT;

std::shared_ptr<eprosima::fastdds::rtps::UDPv4TransportDescriptor> loopback_udp() {
  auto udp = std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>();
  udp->interfaceWhiteList.emplace_back("127.0.0.1");
  udp->maxInitialPeersRange = kLoopbackPeerRange;
  return udp;
}

std::shared_ptr<eprosima::fastdds::rtps::UDPv4TransportDescriptor> any_interface_udp() {
  auto udp = std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>();
  udp->maxInitialPeersRange = kHostPeerRange;
  return udp;
}

void use_loopback_discovery(fdds::DomainParticipantQos& qos) {
  eprosima::fastrtps::rtps::Locator_t peer;
  eprosima::fastrtps::rtps::IPLocator::setIPv4(peer, 127, 0, 0, 1);
  qos.wire_protocol().builtin.initialPeersList.push_back(peer);
}

// Discovery and the DDS Security handshake over UDP on 127.0.0.1 only; the topics' data still
// goes by shared memory. With the handshake on shared memory too, secured pairs of Fast DDS 2.9.1
// on a loaded machine stalled unauthenticated for good (bench/stress/secured-runs.sh; README).
void use_loopback_metatraffic(fdds::DomainParticipantQos& qos) {
  eprosima::fastrtps::rtps::Locator_t udp;
  eprosima::fastrtps::rtps::IPLocator::setIPv4(udp, 127, 0, 0, 1);
  udp.port = 0;  // Fast DDS gives it the participant's well-known metatraffic port
  qos.wire_protocol().builtin.metatrafficUnicastLocatorList.push_back(udp);
}

void apply_transport(Transport transport, fdds::DomainParticipantQos& qos) {
  switch (transport) {
    case Transport::kDefault: return;
    case Transport::kLoopback:
      qos.transport().use_builtin_transports = false;
      qos.transport().user_transports.push_back(loopback_udp());
      use_loopback_discovery(qos);
      return;
    case Transport::kShm:
      qos.transport().use_builtin_transports = false;
      qos.transport().user_transports.push_back(
          std::make_shared<eprosima::fastdds::rtps::SharedMemTransportDescriptor>());
      qos.transport().user_transports.push_back(loopback_udp());
      use_loopback_discovery(qos);
      use_loopback_metatraffic(qos);
      return;
    case Transport::kUdp:
      qos.transport().use_builtin_transports = false;
      qos.transport().user_transports.push_back(any_interface_udp());
      return;
  }
}

Status add_peers(const std::vector<std::string>& peers, fdds::DomainParticipantQos& qos) {
  for (const std::string& peer : peers) {
    auto locator = udp_locator(peer);
    if (!locator && locator.error().code == ErrorCode::kValidation) {
      // A peer started after this one has no name yet (compose, DNS of containers). Leaving it
      // out is safe when the peers list each other: it reaches this participant when it starts.
      spdlog::warn("peer '{}': {}; left out (it finds this participant if it lists it)", peer,
                   locator.error().message);
      continue;
    }
    if (!locator) {
      return make_error(ErrorCode::kConfig, "peer '{}': {}", peer, locator.error().message);
    }
    qos.wire_protocol().builtin.initialPeersList.push_back(*locator);
  }
  return ok_status();
}

Status use_discovery_server(const std::string& server, fdds::DomainParticipantQos& qos) {
  auto locator = udp_locator(server);
  if (!locator) {
    return make_error(ErrorCode::kConfig, "discovery server '{}': {}", server,
                      locator.error().message);
  }
  if (locator->port == 0) locator->port = kDiscoveryServerPort;
  eprosima::fastdds::rtps::RemoteServerAttributes remote;
  // The GUID prefix of server id 0, which `fast-discovery-server -i 0` takes.
  remote.ReadguidPrefix(eprosima::fastdds::rtps::DEFAULT_ROS2_SERVER_GUIDPREFIX);
  remote.metatrafficUnicastLocatorList.push_back(*locator);
  auto& discovery = qos.wire_protocol().builtin.discovery_config;
  discovery.discoveryProtocol = rtps::DiscoveryProtocol_t::CLIENT;
  discovery.m_DiscoveryServers.push_back(remote);
  return ok_status();
}

// Fast DDS 2.9 has no DDS Security for the traffic with a Discovery Server (2.10 added it):
// secured clients and an unsecured server never complete discovery, so refuse it up front.
Status check_security_with_discovery_server(const DdsConfig& config) {
  if (config.security.dir.empty()) return ok_status();
  const char* ros_discovery_server = std::getenv("ROS_DISCOVERY_SERVER");
  const bool from_environment = ros_discovery_server != nullptr && *ros_discovery_server != '\0';
  if (config.discovery_server.empty() && !from_environment) return ok_status();
  return make_error(ErrorCode::kConfig,
                    "DDS Security (--security {}) cannot be combined with a Discovery Server "
                    "({}): Fast DDS 2.9 does not secure Discovery Server traffic (added in "
                    "2.10); use --peers for secured discovery across hosts, or run unsecured",
                    config.security.dir,
                    config.discovery_server.empty()
                        ? fmt::format("ROS_DISCOVERY_SERVER={}", ros_discovery_server)
                        : "--discovery-server " + config.discovery_server);
}

}  // namespace

Result<Transport> parse_transport(const std::string& text) {
  if (text == "default") return Transport::kDefault;
  if (text == "loopback") return Transport::kLoopback;
  if (text == "shm") return Transport::kShm;
  if (text == "udp") return Transport::kUdp;
  return make_error(ErrorCode::kConfig, "unknown transport '{}' (default, loopback, shm or udp)",
                    text);
}

std::vector<std::string> split_list(const std::string& text) {
  std::vector<std::string> items;
  std::istringstream stream(text);
  std::string item;
  while (std::getline(stream, item, ',')) {
    const std::size_t first = item.find_first_not_of(" \t");
    if (first == std::string::npos) continue;  // an empty entry, as in "a,,b" or a trailing ","
    const std::size_t last = item.find_last_not_of(" \t");
    items.push_back(item.substr(first, last - first + 1));
  }
  return items;
}

Result<rtps::Locator_t> udp_locator(const std::string& host_port) {
  std::string host = host_port;
  std::uint16_t port = 0;
  if (const std::size_t colon = host_port.rfind(':'); colon != std::string::npos) {
    host = host_port.substr(0, colon);
    const std::string digits = host_port.substr(colon + 1);
    unsigned value = 0;
    const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
    if (digits.empty() || error != std::errc() || end != digits.data() + digits.size() ||
        value < 1 || value > 65535) {
      return make_error(ErrorCode::kConfig, "port '{}' is not a number in 1..65535", digits);
    }
    port = static_cast<std::uint16_t>(value);
  }
  if (host.empty()) return make_error(ErrorCode::kConfig, "no host before the port");
  rtps::Locator_t locator;
  locator.kind = LOCATOR_KIND_UDPv4;
  if (!rtps::IPLocator::isIPv4(host)) {
    // A name: the first IPv4 address it resolves to now (no /etc/hosts entry needed for an IP).
    const auto addresses = rtps::IPLocator::resolveNameDNS(host).first;
    if (addresses.empty()) {
      return make_error(ErrorCode::kValidation,
                        "'{}' is neither an IPv4 address nor a name that resolves to one now",
                        host);
    }
    host = *addresses.begin();
  }
  if (!rtps::IPLocator::setIPv4(locator, host)) {
    return make_error(ErrorCode::kConfig, "'{}' is not an IPv4 address", host);
  }
  locator.port = port;
  return locator;
}

Result<std::unique_ptr<ServiceContext>> ServiceContext::create(const DdsConfig& config) {
  if (config.domain_id < 0 || config.domain_id > 232) {
    return make_error(ErrorCode::kConfig, "domain id {} out of range 0..232", config.domain_id);
  }
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  if (!config.profile_file.empty() &&
      factory->load_XML_profiles_file(config.profile_file) != ReturnCode_t::RETCODE_OK) {
    return make_error(ErrorCode::kConfig, "{}: cannot load Fast DDS XML profiles",
                      config.profile_file);
  }
  fdds::DomainParticipantQos qos = factory->get_default_participant_qos();
  if (!config.participant_profile.empty()) {
    if (factory->get_participant_qos_from_profile(config.participant_profile, qos) !=
        ReturnCode_t::RETCODE_OK) {
      return make_error(ErrorCode::kConfig, "no participant profile '{}' in the XML profiles",
                        config.participant_profile);
    }
  } else {
    qos.name(config.participant_name);
    // A crashed peer is dropped after 3 s (default 20 s), so writers stop waiting for its
    // acknowledgments and a restarted service is matched afresh quickly.
    qos.wire_protocol().builtin.discovery_config.leaseDuration =
        eprosima::fastrtps::Duration_t(3, 0);
    qos.wire_protocol().builtin.discovery_config.leaseDuration_announcementperiod =
        eprosima::fastrtps::Duration_t(1, 0);
    apply_transport(config.transport, qos);
  }
  if (auto peers = add_peers(config.peers, qos); !peers) return peers.error();
  if (auto refused = check_security_with_discovery_server(config); !refused) {
    return refused.error();
  }
  if (!config.discovery_server.empty()) {
    if (auto client = use_discovery_server(config.discovery_server, qos); !client) {
      return client.error();
    }
  }
  if (auto secured = apply_security(config.security, qos); !secured) return secured.error();
  if (config.security.dir.empty()) {
    spdlog::warn(
        "participant '{}' on domain {} is unsecured: any participant on the domain may read and "
        "publish its topics (give --security DIR or STREAK_SECURITY for DDS Security)",
        config.participant_name, config.domain_id);
  }
  std::unique_ptr<ServiceContext> ctx(new ServiceContext(config));
  // The listener takes participant discovery only (mask none), so readers keep their own
  // on_data_available.
  if (!config.security.dir.empty()) ctx->peer_roles_ = std::make_unique<detail::PeerRoles>();
  ctx->participant_ =
      factory->create_participant(static_cast<fdds::DomainId_t>(config.domain_id), qos,
                                  ctx->peer_roles_.get(), fdds::StatusMask::none());
  if (ctx->participant_ == nullptr) {
    // With DDS Security, Fast DDS logs the reason (certificate, permissions) just before.
    return make_error(
        ErrorCode::kDds, "cannot create a DomainParticipant on domain {}{}", config.domain_id,
        config.security.dir.empty() ? ""
                                    : fmt::format(" with identity {} of {}",
                                                  config.security.identity, config.security.dir));
  }
  ctx->publisher_ = ctx->participant_->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
  ctx->subscriber_ = ctx->participant_->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
  if (ctx->publisher_ == nullptr || ctx->subscriber_ == nullptr) {
    return make_error(ErrorCode::kDds, "cannot create publisher/subscriber on domain {}",
                      config.domain_id);
  }
  spdlog::debug("participant '{}' on domain {}", config.participant_name, config.domain_id);
  if (!config.peers.empty()) {
    spdlog::info("participant '{}': initial peers {}", config.participant_name,
                 fmt::join(config.peers, ", "));
  }
  if (!config.discovery_server.empty()) {
    spdlog::info("participant '{}': client of the Discovery Server at {}", config.participant_name,
                 config.discovery_server);
  }
  return ctx;
}

ServiceContext::ServiceContext(const DdsConfig& config) : config_(config) {}

ServiceContext::~ServiceContext() {
  if (participant_ != nullptr) {
    // Readers and writers belong to the services, which are destroyed before the context.
    participant_->delete_contained_entities();
    fdds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
  }
}

WriterCheck ServiceContext::check_writer(
    const eprosima::fastrtps::rtps::InstanceHandle_t& publication, RoleSet writers,
    const std::string* household) const {
  if (!peer_roles_) return WriterCheck::kAllowed;
  const auto writer = eprosima::fastrtps::rtps::iHandle2GUID(publication);
  if (writer.guidPrefix == participant_->guid().guidPrefix) return WriterCheck::kAllowed;
  const auto identity = peer_roles_->identity_of(writer.guidPrefix);
  if (!identity || !writers.contains(identity->role)) return WriterCheck::kRoleMayNotWrite;
  const auto& households = identity->households;
  if (household == nullptr || households.empty() ||
      std::find(households.begin(), households.end(), *household) != households.end()) {
    return WriterCheck::kAllowed;
  }
  return WriterCheck::kOtherHousehold;
}

std::vector<ServiceContext::UnauthenticatedPeer> ServiceContext::unauthenticated_peers(
    std::chrono::milliseconds at_least) const {
  std::vector<UnauthenticatedPeer> peers;
  if (!peer_roles_) return peers;
  for (const detail::PeerRoles::Pending& pending : peer_roles_->pending(at_least)) {
    UnauthenticatedPeer peer{detail::guid_prefix_text(pending.prefix),
                             pending.name,
                             pending.role,
                             std::chrono::duration_cast<std::chrono::milliseconds>(pending.waiting),
                             {}};
    std::lock_guard lock(topics_mutex_);
    for (const TopicAccess& access : kTopicAccess) {
      if (topics_.count(access.name) == 0) continue;
      if (access.writers.contains(pending.role) || access.readers.contains(pending.role)) {
        peer.topics.emplace_back(access.name);
      }
    }
    peers.push_back(std::move(peer));
  }
  return peers;
}

std::string ServiceContext::participant_key() const {
  return detail::guid_prefix_text(participant_->guid().guidPrefix);
}

Result<fdds::Topic*> ServiceContext::topic_of(const char* name, fdds::TypeSupport (*make_type)()) {
  std::lock_guard lock(topics_mutex_);
  if (auto it = topics_.find(name); it != topics_.end()) return it->second;
  fdds::TypeSupport type = make_type();
  // In ROS 2 mode the type goes by rmw's name: DDS matches writers and readers by topic and type
  // name, and the bytes are the same (the generated serializer does not depend on the name).
  const std::string type_name = dds_type_name(type.get_type_name(), config_.naming);
  type->setName(type_name.c_str());
  const std::string topic_name = dds_topic_name(name, config_.naming);
  if (type.register_type(participant_) != ReturnCode_t::RETCODE_OK) {
    return make_error(ErrorCode::kDds, "cannot register type {} for topic {}", type_name,
                      topic_name);
  }
  fdds::Topic* topic = participant_->create_topic(topic_name, type_name, fdds::TOPIC_QOS_DEFAULT);
  if (topic == nullptr) return make_error(ErrorCode::kDds, "cannot create topic {}", topic_name);
  topics_.emplace(name, topic);
  return topic;
}

}  // namespace streak::dds
