// SPDX-License-Identifier: Apache-2.0
// The roles that may take part in the pipeline: the five services, the observer tools
// (streak-echo, streak-launch's watcher) and a robot. With DDS Security each participant has the
// identity of one role, and the topic table (topics.hpp) says which roles write and read each
// topic; the permissions documents are generated from it (tools/security).
#pragma once

#include <array>
#include <cstdint>
#include <initializer_list>
#include <string>
#include <string_view>
#include <vector>

#include "streak/core/result.hpp"

namespace streak::dds {

enum class Role : std::uint8_t {
  kIngest,
  kGraph,
  kBuffer,
  kTrain,
  kPredict,
  kEcho,   // observer: reads every topic, writes none
  kRobot,  // writes raw observations and prediction requests, reads predictions
};

inline constexpr std::array<Role, 7> kRoles = {Role::kIngest, Role::kGraph,   Role::kBuffer,
                                               Role::kTrain,  Role::kPredict, Role::kEcho,
                                               Role::kRobot};

// "ingest", "graph", "buffer", "train", "predict", "echo", "robot": also the default identity
// (certificate folder) of the executable of that role.
const char* role_name(Role role);
Result<Role> parse_role(std::string_view text);

// The role in a certificate subject, its OU (make-certs.sh issues O=STREAK, OU=ROLE, CN=NAME),
// in OpenSSL's one-line form ("/O=STREAK/OU=robot/CN=kitchen-robot") or RFC 2253
// ("CN=kitchen-robot,OU=robot,O=STREAK"); kValidation without an OU naming a role.
Result<Role> role_of_subject(std::string_view subject);

// The households a certificate subject limits its holder to: its L attributes (make-certs.sh
// NAME:robot:household0,household1 issues L=household0, L=household1), in subject order; empty
// when it names none, and then the holder is not limited to any.
std::vector<std::string> households_of_subject(std::string_view subject);

// A set of roles, written as a list in the topic table: RoleSet{Role::kGraph, Role::kEcho}.
class RoleSet {
 public:
  constexpr RoleSet(std::initializer_list<Role> roles) {
    for (const Role role : roles) bits_ |= bit(role);
  }
  constexpr bool contains(Role role) const { return (bits_ & bit(role)) != 0; }

 private:
  static constexpr std::uint32_t bit(Role role) { return 1u << static_cast<std::uint32_t>(role); }
  std::uint32_t bits_ = 0;
};

}  // namespace streak::dds
