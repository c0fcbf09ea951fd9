// SPDX-License-Identifier: Apache-2.0
// PeerRoles: with DDS Security, the role of every authenticated remote participant, read from the
// certificate subject in its PKI-DH identity token (property dds.cert.sn), so a reader can check
// per sample that the writer's participant has a role the topic table lets write the topic.
// Access control already refuses other writers; this is the second line of defence.
#pragma once

#include <map>
#include <mutex>
#include <optional>

#include <fastdds/dds/domain/DomainParticipantListener.hpp>

#include "streak/dds/roles.hpp"

namespace streak::dds::detail {

class PeerRoles final : public eprosima::fastdds::dds::DomainParticipantListener {
 public:
  void on_participant_discovery(eprosima::fastdds::dds::DomainParticipant* participant,
                                eprosima::fastrtps::rtps::ParticipantDiscoveryInfo&& info) override;

  // The role of an authenticated participant; empty if unknown (not discovered, or no OU role).
  std::optional<Role> role_of(const eprosima::fastrtps::rtps::GuidPrefix_t& participant) const;

 private:
  mutable std::mutex mutex_;
  std::map<eprosima::fastrtps::rtps::GuidPrefix_t, Role> roles_;
};

}  // namespace streak::dds::detail
