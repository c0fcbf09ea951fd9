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

namespace {

// The values of attribute `name` ("OU=", "L=") in a subject of either form, in order.
std::vector<std::string_view> attribute_values(std::string_view subject, std::string_view name) {
  std::vector<std::string_view> values;
  for (std::size_t at = subject.find(name); at != std::string_view::npos;
       at = subject.find(name, at + 1)) {
    if (at != 0 && subject[at - 1] != '/' && subject[at - 1] != ',' && subject[at - 1] != ' ') {
      continue;  // the tail of another attribute's name
    }
    const std::size_t begin = at + name.size();
    values.push_back(subject.substr(begin, subject.find_first_of("/,+", begin) - begin));
  }
  return values;
}

}  // namespace

Result<Role> role_of_subject(std::string_view subject) {
  const auto units = attribute_values(subject, "OU=");
  if (!units.empty()) {
    if (auto role = parse_role(units.front())) return *role;
  }
  return make_error(ErrorCode::kValidation, "no OU naming a role in certificate subject '{}'",
                    subject);
}

std::vector<std::string> households_of_subject(std::string_view subject) {
  std::vector<std::string> households;
  for (const std::string_view value : attribute_values(subject, "L=")) {
    households.emplace_back(value);
  }
  return households;
}

}  // namespace streak::dds
