// SPDX-License-Identifier: Apache-2.0
// Role names.
#include "streak/dds/roles.hpp"

#include "streak/core/enum_names.hpp"

namespace streak::dds {

const char* role_name(Role role) {
  switch (role) {
    case Role::kIngest: return "ingest";
    case Role::kGraph: return "graph";
    case Role::kBuffer: return "buffer";
    case Role::kTrain: return "train";
    case Role::kPredict: return "predict";
    case Role::kEcho: return "echo";
    case Role::kRobot: return "robot";
  }
  return "?";
}

Result<Role> parse_role(std::string_view text) {
  return parse_enum(text, kRoles, role_name, "role");
}

Result<Role> role_of_subject(std::string_view subject) {
  for (std::size_t at = subject.find("OU="); at != std::string_view::npos;
       at = subject.find("OU=", at + 1)) {
    if (at != 0 && subject[at - 1] != '/' && subject[at - 1] != ',' && subject[at - 1] != ' ') {
      continue;  // the tail of another attribute's name
    }
    const std::size_t begin = at + 3;
    const std::string_view ou = subject.substr(begin, subject.find_first_of("/,+", begin) - begin);
    auto role = parse_role(ou);
    if (!role) break;
    return *role;
  }
  return make_error(ErrorCode::kValidation, "no OU naming a role in certificate subject '{}'",
                    subject);
}

}  // namespace streak::dds
