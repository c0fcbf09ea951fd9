// SPDX-License-Identifier: Apache-2.0
// How the topic table's names go on the wire. kPlain (the default): topic "streak/graph/state",
// type "streak::msg::GraphState", as the IDL spells them. kRos2: the names rmw_fastrtps (and
// rmw_cyclonedds) give the ROS 2 topic /streak/graph/state of message streak_msgs/msg/GraphState,
// topic "rt/streak/graph/state" and type "streak_msgs::msg::dds_::GraphState_", so that a ROS 2
// node with the interface package ros2/streak_msgs reads and writes them. The bytes are the same
// in both modes: every IDL type is @final (plain XCDR1), as a ROS 2 message is.
#pragma once

#include <string>
#include <string_view>

#include "streak/core/result.hpp"

namespace streak::dds {

enum class Naming { kPlain, kRos2 };

// The ROS 2 interface package of the IDL module streak::msg, and rmw's prefix of a ROS 2 topic
// (services would take "rq" and "rr": the pipeline has none, its request and answer are topics).
inline constexpr std::string_view kRos2Package = "streak_msgs";
inline constexpr std::string_view kRos2TopicPrefix = "rt";

// "plain" or "ros2"; kConfig otherwise.
Result<Naming> parse_naming(const std::string& text);
const char* naming_name(Naming naming);

// The DDS topic of a table name ("streak/graph/state"): itself, or "rt/streak/graph/state".
std::string dds_topic_name(std::string_view topic, Naming naming);

// The ROS 2 topic of a table name: "/streak/graph/state".
std::string ros2_topic_name(std::string_view topic);

// The DDS type name of a fastddsgen type name ("streak::msg::GraphState"): itself, or
// "streak_msgs::msg::dds_::GraphState_". Aborts for a type outside the module streak::msg (every
// topic type is in it: a broken invariant, not an input error).
std::string dds_type_name(std::string_view idl_type, Naming naming);

// The ROS 2 message of a fastddsgen type name: "streak_msgs/msg/GraphState".
std::string ros2_message_name(std::string_view idl_type);

}  // namespace streak::dds
