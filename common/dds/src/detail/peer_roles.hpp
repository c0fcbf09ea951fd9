// SPDX-License-Identifier: Apache-2.0
// PeerRoles: with DDS Security, the role of every authenticated remote participant (and the
// households its certificate limits it to), so a reader can check per sample that the writer's
// participant has a role the topic table lets write the topic, and names one of its households.
// Access control already refuses other writers; this is the second line of defence.
//
// Participant discovery data is not authenticated (anyone can announce any GUID prefix and any
// identity token, and every announcement overwrites the last), so a role is bound only when Fast
// DDS reports the participant AUTHORIZED, from an announced certificate subject that hashes to its
// GUID prefix (detail/subject_key.hpp), and nothing announced later changes it: a disagreeing
// update is logged and ignored. The binding ends when Fast DDS drops or removes the participant.
//
// It also knows which participants announce an identity (a subject that hashes to their key) and
// have not authenticated: Fast DDS 2.9 does not retry a handshake that stalled, so such a pair
// stays cut until one side is a new participant (see ServiceContext::unauthenticated_peers).
#pragma once

#include <chrono>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include <fastdds/dds/domain/DomainParticipantListener.hpp>

#include "streak/dds/roles.hpp"

namespace streak::dds::detail {

// "b8.62.38.b7.89.14.f8.f1.06.c7.cf.a8", as Fast DDS prints a GUID prefix.
std::string guid_prefix_text(const eprosima::fastrtps::rtps::GuidPrefix_t& prefix);

class PeerRoles final : public eprosima::fastdds::dds::DomainParticipantListener {
 public:
  void on_participant_discovery(eprosima::fastdds::dds::DomainParticipant* participant,
                                eprosima::fastrtps::rtps::ParticipantDiscoveryInfo&& info) override;
  void onParticipantAuthentication(
      eprosima::fastdds::dds::DomainParticipant* participant,
      eprosima::fastrtps::rtps::ParticipantAuthenticationInfo&& info) override;

  // What an authenticated participant's certificate says: its role and the households it limits
  // it to (none: not limited). Empty if unknown (not authenticated, or no subject with an OU role
  // that hashes to its key).
  struct Identity {
    Role role;
    std::vector<std::string> households;
  };
  std::optional<Identity> identity_of(
      const eprosima::fastrtps::rtps::GuidPrefix_t& participant) const;

  struct Pending {
    eprosima::fastrtps::rtps::GuidPrefix_t prefix;
    std::string name;  // as announced
    Role role;         // of the subject it announces
    std::chrono::steady_clock::duration waiting;
  };
  // Participants that announce an identity of some role and have been neither authenticated nor
  // refused for at least `at_least` since they were discovered.
  std::vector<Pending> pending(std::chrono::steady_clock::duration at_least) const;

 private:
  // Distinct subjects remembered per participant before it authenticates: a spoofer announcing
  // the same prefix adds at most this many before the genuine one, which is kept.
  static constexpr std::size_t kMaxSubjects = 8;

  struct Peer {
    std::string name;                     // as announced: for the log only
    std::vector<std::string> subjects;    // announced before authentication, first ones kept
    std::optional<Role> role;             // bound at authentication
    std::vector<std::string> households;  // of the certificate, bound with the role
    bool authenticated = false;
    bool refused = false;  // failed authentication
    bool disagreement_logged = false;
    std::chrono::steady_clock::time_point discovered = std::chrono::steady_clock::now();
  };

  mutable std::mutex mutex_;
  std::map<eprosima::fastrtps::rtps::GuidPrefix_t, Peer> peers_;
};

}  // namespace streak::dds::detail
