// SPDX-License-Identifier: Apache-2.0
// The topic table of streak-echo (see topic_table.hpp).
#include "topic_table.hpp"

#include "message_json.hpp"
#include "streak/dds/reader.hpp"
#include "streak/dds/topics.hpp"

namespace streak::echo {
namespace {

template <class TypeSupportT>
class TypedSubscription final : public Subscription {
 public:
  explicit TypedSubscription(std::unique_ptr<dds::Reader<TypeSupportT>> reader)
      : reader_(std::move(reader)) {}
  int matched() const override { return reader_->matched(); }

 private:
  std::unique_ptr<dds::Reader<TypeSupportT>> reader_;
};

template <class TypeSupportT>
EchoTopic entry(const dds::TopicDef<TypeSupportT>& def) {
  using Data = typename TypeSupportT::type;
  EchoTopic topic;
  topic.name = def.name;
  topic.type_name = TypeSupportT().getName();
  topic.qos = def.qos;
  topic.summary = def.summary;
  topic.subscribe = [def](dds::ServiceContext& ctx,
                          JsonCallback on_json) -> Result<std::unique_ptr<Subscription>> {
    auto reader = dds::Reader<TypeSupportT>::create(
        ctx, def, [on_json = std::move(on_json)](Data&& data) { on_json(to_json(data)); });
    if (!reader) return reader.error();
    return std::unique_ptr<Subscription>(new TypedSubscription<TypeSupportT>(std::move(*reader)));
  };
  return topic;
}

}  // namespace

const std::vector<EchoTopic>& echo_topics() {
  static const std::vector<EchoTopic> table = dds::from_all_topics(
      [](const auto&... def) { return std::vector<EchoTopic>{entry(def)...}; });
  return table;
}

const EchoTopic* find_echo_topic(std::string_view name) {
  for (const EchoTopic& topic : echo_topics()) {
    // Also as a ROS 2 user writes it: /streak/graph/state, or the DDS name rt/streak/graph/state.
    if (name == topic.name || name == dds::ros2_topic_name(topic.name) ||
        name == dds::dds_topic_name(topic.name, dds::Naming::kRos2)) {
      return &topic;
    }
  }
  return nullptr;
}

}  // namespace streak::echo
