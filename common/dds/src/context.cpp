// SPDX-License-Identifier: Apache-2.0
// Participant creation with the chosen transport, and the topic cache.
#include "streak/dds/context.hpp"

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastdds/rtps/transport/shared_mem/SharedMemTransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>
#include <spdlog/spdlog.h>

#include "detail/peer_roles.hpp"

namespace streak::dds {
namespace fdds = eprosima::fastdds::dds;
namespace {

// Participants per host that unicast discovery probes on loopback (Fast DDS default: 4). Tests
// and the all-in-one runner put several participants on one host.
constexpr std::uint32_t kLoopbackPeerRange = 32;

std::shared_ptr<eprosima::fastdds::rtps::UDPv4TransportDescriptor> loopback_udp() {
  auto udp = std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>();
  udp->interfaceWhiteList.emplace_back("127.0.0.1");
  udp->maxInitialPeersRange = kLoopbackPeerRange;
  return udp;
}

void use_loopback_discovery(fdds::DomainParticipantQos& qos) {
  eprosima::fastrtps::rtps::Locator_t peer;
  eprosima::fastrtps::rtps::IPLocator::setIPv4(peer, 127, 0, 0, 1);
  qos.wire_protocol().builtin.initialPeersList.push_back(peer);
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
      return;
  }
}

}  // namespace

Result<Transport> parse_transport(const std::string& text) {
  if (text == "default") return Transport::kDefault;
  if (text == "loopback") return Transport::kLoopback;
  if (text == "shm") return Transport::kShm;
  return make_error(ErrorCode::kConfig, "unknown transport '{}' (default, loopback or shm)", text);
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
  if (auto secured = apply_security(config.security, qos); !secured) return secured.error();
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

bool ServiceContext::writer_has_role(const eprosima::fastrtps::rtps::InstanceHandle_t& publication,
                                     RoleSet writers) const {
  if (!peer_roles_) return true;
  const auto writer = eprosima::fastrtps::rtps::iHandle2GUID(publication);
  if (writer.guidPrefix == participant_->guid().guidPrefix) return true;
  const std::optional<Role> role = peer_roles_->role_of(writer.guidPrefix);
  return role && writers.contains(*role);
}

Result<fdds::Topic*> ServiceContext::topic_of(const char* name, fdds::TypeSupport (*make_type)()) {
  std::lock_guard lock(topics_mutex_);
  if (auto it = topics_.find(name); it != topics_.end()) return it->second;
  fdds::TypeSupport type = make_type();
  if (type.register_type(participant_) != ReturnCode_t::RETCODE_OK) {
    return make_error(ErrorCode::kDds, "cannot register type {} for topic {}", type.get_type_name(),
                      name);
  }
  fdds::Topic* topic =
      participant_->create_topic(name, type.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
  if (topic == nullptr) return make_error(ErrorCode::kDds, "cannot create topic {}", name);
  topics_.emplace(name, topic);
  return topic;
}

}  // namespace streak::dds
