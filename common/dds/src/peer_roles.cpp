// SPDX-License-Identifier: Apache-2.0
// Remote participants' roles, bound at authentication (see detail/peer_roles.hpp).
#include "detail/peer_roles.hpp"

#include <algorithm>
#include <sstream>

#include <spdlog/spdlog.h>

#include "detail/subject_key.hpp"

namespace streak::dds::detail {
namespace rtps = eprosima::fastrtps::rtps;

namespace {

// The certificate subject PKI-DH puts in a participant's identity token.
std::string subject_of(const rtps::IdentityToken& token) {
  for (const rtps::Property& property : token.properties()) {
    if (property.name() == "dds.cert.sn") return property.value();
  }
  return "";
}

}  // namespace

std::string guid_prefix_text(const rtps::GuidPrefix_t& prefix) {
  std::ostringstream text;
  text << prefix;
  return text.str();
}

void PeerRoles::on_participant_discovery(eprosima::fastdds::dds::DomainParticipant* /*self*/,
                                         rtps::ParticipantDiscoveryInfo&& info) {
  const rtps::GuidPrefix_t prefix = info.info.m_guid.guidPrefix;
  const std::string name = info.info.m_participantName.c_str();
  std::lock_guard lock(mutex_);
  switch (info.status) {
    case rtps::ParticipantDiscoveryInfo::DISCOVERED_PARTICIPANT:
    case rtps::ParticipantDiscoveryInfo::CHANGED_QOS_PARTICIPANT: {
      const std::string subject = subject_of(info.info.identity_token_);
      Peer& peer = peers_[prefix];
      if (peer.name.empty()) peer.name = name;
      if (!peer.authenticated) {
        if (!subject.empty() && peer.subjects.size() < kMaxSubjects &&
            std::find(peer.subjects.begin(), peer.subjects.end(), subject) == peer.subjects.end()) {
          peer.subjects.push_back(subject);
        }
        return;
      }
      const auto announced = role_of_subject(subject);
      if (announced && peer.role == *announced) return;
      if (!peer.disagreement_logged) {
        peer.disagreement_logged = true;
        spdlog::warn(
            "participant {} ('{}'): a discovery update announces subject '{}', but it "
            "authenticated as {}; the update's identity is ignored",
            guid_prefix_text(prefix), name, subject, peer.role ? role_name(*peer.role) : "no role");
      }
      return;
    }
    case rtps::ParticipantDiscoveryInfo::REMOVED_PARTICIPANT:
    case rtps::ParticipantDiscoveryInfo::DROPPED_PARTICIPANT: {
      const auto it = peers_.find(prefix);
      if (it != peers_.end() && it->second.authenticated) {
        spdlog::info("participant {} ('{}', {}) {}", guid_prefix_text(prefix), it->second.name,
                     it->second.role ? role_name(*it->second.role) : "no role",
                     info.status == rtps::ParticipantDiscoveryInfo::DROPPED_PARTICIPANT
                         ? "dropped: its lease expired"
                         : "left");
      }
      if (it != peers_.end()) peers_.erase(it);
      return;
    }
  }
}

void PeerRoles::onParticipantAuthentication(eprosima::fastdds::dds::DomainParticipant* /*self*/,
                                            rtps::ParticipantAuthenticationInfo&& info) {
  const rtps::GuidPrefix_t prefix = info.guid.guidPrefix;
  std::lock_guard lock(mutex_);
  Peer& peer = peers_[prefix];
  if (info.status != rtps::ParticipantAuthenticationInfo::AUTHORIZED_PARTICIPANT) {
    spdlog::warn("participant {} ('{}') failed authentication; nothing of it is read",
                 guid_prefix_text(prefix), peer.name);
    peer.refused = true;
    peer.subjects.clear();
    return;
  }
  peer.authenticated = true;
  peer.disagreement_logged = false;
  peer.role.reset();
  peer.households.clear();
  for (const std::string& subject : peer.subjects) {
    if (!subject_matches_participant_key(subject, prefix)) continue;
    if (auto role = role_of_subject(subject)) {
      peer.role = *role;
      peer.households = households_of_subject(subject);
      spdlog::info("participant {} ('{}') authenticated as {} ({})", guid_prefix_text(prefix),
                   peer.name, role_name(*role), subject);
    } else {
      spdlog::warn("participant {} ('{}') authenticated: {}; its samples are dropped",
                   guid_prefix_text(prefix), peer.name, role.error().message);
    }
    peer.subjects.clear();
    return;
  }
  spdlog::warn(
      "participant {} ('{}') authenticated, but none of the {} subject(s) it announced is the "
      "certificate's (they do not hash to its key); its samples are dropped",
      guid_prefix_text(prefix), peer.name, peer.subjects.size());
  peer.subjects.clear();
}

std::optional<PeerRoles::Identity> PeerRoles::identity_of(
    const rtps::GuidPrefix_t& participant) const {
  std::lock_guard lock(mutex_);
  const auto it = peers_.find(participant);
  if (it == peers_.end() || !it->second.authenticated || !it->second.role) return std::nullopt;
  return Identity{*it->second.role, it->second.households};
}

std::vector<PeerRoles::Pending> PeerRoles::pending(
    std::chrono::steady_clock::duration at_least) const {
  const auto now = std::chrono::steady_clock::now();
  std::lock_guard lock(mutex_);
  std::vector<Pending> pending;
  for (const auto& [prefix, peer] : peers_) {
    if (peer.authenticated || peer.refused || now - peer.discovered < at_least) continue;
    for (const std::string& subject : peer.subjects) {
      const auto role = role_of_subject(subject);
      if (!role || !subject_matches_participant_key(subject, prefix)) continue;
      pending.push_back({prefix, peer.name, *role, now - peer.discovered});
      break;
    }
  }
  return pending;
}

}  // namespace streak::dds::detail
