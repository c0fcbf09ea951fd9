// SPDX-License-Identifier: Apache-2.0
// Remote participants' roles from their identity tokens (see detail/peer_roles.hpp).
#include "detail/peer_roles.hpp"

#include <spdlog/spdlog.h>

namespace streak::dds::detail {
namespace rtps = eprosima::fastrtps::rtps;

namespace {

// The certificate subject PKI-DH puts in a participant's identity token.
const std::string* subject_of(const rtps::IdentityToken& token) {
  for (const rtps::Property& property : token.properties()) {
    if (property.name() == "dds.cert.sn") return &property.value();
  }
  return nullptr;
}

}  // namespace

void PeerRoles::on_participant_discovery(eprosima::fastdds::dds::DomainParticipant* /*self*/,
                                         rtps::ParticipantDiscoveryInfo&& info) {
  const rtps::GuidPrefix_t prefix = info.info.m_guid.guidPrefix;
  std::lock_guard lock(mutex_);
  switch (info.status) {
    case rtps::ParticipantDiscoveryInfo::DISCOVERED_PARTICIPANT:
    case rtps::ParticipantDiscoveryInfo::CHANGED_QOS_PARTICIPANT: {
      const std::string* subject = subject_of(info.info.identity_token_);
      auto role = role_of_subject(subject != nullptr ? *subject : "");
      if (!role) {
        spdlog::warn("participant {}: {}; its samples are dropped",
                     info.info.m_participantName.c_str(), role.error().message);
        roles_.erase(prefix);
        return;
      }
      roles_[prefix] = *role;
      return;
    }
    case rtps::ParticipantDiscoveryInfo::REMOVED_PARTICIPANT:
    case rtps::ParticipantDiscoveryInfo::DROPPED_PARTICIPANT: roles_.erase(prefix); return;
  }
}

std::optional<Role> PeerRoles::role_of(const rtps::GuidPrefix_t& participant) const {
  std::lock_guard lock(mutex_);
  const auto it = roles_.find(participant);
  if (it == roles_.end()) return std::nullopt;
  return it->second;
}

}  // namespace streak::dds::detail
