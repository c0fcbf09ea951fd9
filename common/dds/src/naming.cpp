// SPDX-License-Identifier: Apache-2.0
// The wire names of both naming modes (see naming.hpp); the ROS 2 forms are rmw_fastrtps's: topic
// prefix "rt" before the fully qualified ROS name, type "<package>::msg::dds_::<Message>_".
#include "streak/dds/naming.hpp"

#include <cstdio>
#include <cstdlib>

#include <fmt/format.h>

namespace streak::dds {
namespace {

constexpr std::string_view kIdlModule = "streak::msg::";

// "GraphState" of "streak::msg::GraphState".
std::string_view message_of(std::string_view idl_type) {
  if (idl_type.rfind(kIdlModule, 0) != 0 ||
      idl_type.find(':', kIdlModule.size()) != std::string_view::npos ||
      idl_type.size() == kIdlModule.size()) {
    std::fprintf(stderr, "streak: type '%.*s' is not a type of the module streak::msg\n",
                 static_cast<int>(idl_type.size()), idl_type.data());
    std::abort();
  }
  return idl_type.substr(kIdlModule.size());
}

}  // namespace

Result<Naming> parse_naming(const std::string& text) {
  if (text == "plain") return Naming::kPlain;
  if (text == "ros2") return Naming::kRos2;
  return make_error(ErrorCode::kConfig, "unknown naming '{}' (plain or ros2)", text);
}

const char* naming_name(Naming naming) { return naming == Naming::kRos2 ? "ros2" : "plain"; }

std::string dds_topic_name(std::string_view topic, Naming naming) {
  if (naming == Naming::kPlain) return std::string(topic);
  return fmt::format("{}{}", kRos2TopicPrefix, ros2_topic_name(topic));
}

std::string ros2_topic_name(std::string_view topic) { return fmt::format("/{}", topic); }

std::string dds_type_name(std::string_view idl_type, Naming naming) {
  const std::string_view message = message_of(idl_type);
  if (naming == Naming::kPlain) return std::string(idl_type);
  return fmt::format("{}::msg::dds_::{}_", kRos2Package, message);
}

std::string ros2_message_name(std::string_view idl_type) {
  return fmt::format("{}/msg/{}", kRos2Package, message_of(idl_type));
}

}  // namespace streak::dds
