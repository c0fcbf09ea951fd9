// SPDX-License-Identifier: Apache-2.0
// streak-echo's topic table: every topic of streak/dds/topics.hpp with its type name, QoS profile
// and a way to subscribe to it that hands each sample over as JSON (message_json.hpp). Built from
// the topic definitions themselves (dds::kAllTopics), so a topic added there is here too, and the
// reader gets the topic's own QoS (a late echo of a TRANSIENT_LOCAL topic sees its history).
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "streak/dds/context.hpp"

namespace streak::echo {

// Receives every valid sample as JSON, on a Fast DDS listener thread.
using JsonCallback = std::function<void(nlohmann::json&&)>;

// A live reader on one topic; samples stop arriving when it is destroyed.
class Subscription {
 public:
  virtual ~Subscription() = default;
  virtual int matched() const = 0;  // writers matched right now
};

struct EchoTopic {
  const char* name = "";  // "streak/graph/state"
  std::string type_name;  // "streak::msg::GraphState"
  dds::QosProfile qos = dds::QosProfile::kStream;
  const char* summary = "";
  std::function<Result<std::unique_ptr<Subscription>>(dds::ServiceContext&, JsonCallback)>
      subscribe;
};

// Every topic of the pipeline, in the order of topics.hpp.
const std::vector<EchoTopic>& echo_topics();
// The entry named `name` ("streak/graph/state", or its ROS 2 forms "/streak/graph/state" and
// "rt/streak/graph/state"), or nullptr.
const EchoTopic* find_echo_topic(std::string_view name);

}  // namespace streak::echo
