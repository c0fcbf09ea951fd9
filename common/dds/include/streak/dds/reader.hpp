// SPDX-License-Identifier: Apache-2.0
// Reader<T>: a DataReader on a topic of the table, with the topic's QoS, handing every valid
// sample to a callback on Fast DDS's listener thread. Services keep that callback short: they
// push into their Inbox and do the work on their own thread. With DDS Security a sample whose
// writer's participant has no role the table lets write the topic, or (a sample naming a
// household) whose certificate limits it to other households, is dropped and logged.
#pragma once

#include <functional>
#include <memory>
#include <string>

#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <spdlog/spdlog.h>

#include "streak/dds/context.hpp"

namespace streak::dds {

template <class TypeSupportT>
class Reader : private eprosima::fastdds::dds::DataReaderListener {
 public:
  using Data = typename TypeSupportT::type;
  using Callback = std::function<void(Data&&)>;

  static Result<std::unique_ptr<Reader>> create(ServiceContext& ctx,
                                                const TopicDef<TypeSupportT>& def,
                                                Callback on_sample) {
    auto topic = ctx.topic(def);
    if (!topic) return topic.error();
    std::unique_ptr<Reader> self(new Reader(ctx, def, std::move(on_sample)));
    self->reader_ = ctx.subscriber()->create_datareader(*topic, reader_qos(def.qos), self.get());
    if (self->reader_ == nullptr) {
      return make_error(ErrorCode::kDds, "cannot create reader on {}{}", def.name,
                        denial_hint(ctx.security(), "subscribe"));
    }
    return self;
  }

  ~Reader() override {
    if (reader_ == nullptr) return;  // create() failed (e.g. access control denied the reader)
    reader_->set_listener(nullptr);
    ctx_.subscriber()->delete_datareader(reader_);
  }
  Reader(const Reader&) = delete;
  Reader& operator=(const Reader&) = delete;

  int matched() const {
    eprosima::fastdds::dds::SubscriptionMatchedStatus status;
    reader_->get_subscription_matched_status(status);
    return status.current_count;
  }

 private:
  Reader(ServiceContext& ctx, const TopicDef<TypeSupportT>& def, Callback on_sample)
      : ctx_(ctx), name_(def.name), writers_(def.writers), on_sample_(std::move(on_sample)) {}

  void on_data_available(eprosima::fastdds::dds::DataReader* reader) override {
    Data data;
    eprosima::fastdds::dds::SampleInfo info;
    while (reader->take_next_sample(&data, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      const std::string* household = nullptr;
      if constexpr (requires { data.household(); }) household = &data.household();
      const WriterCheck check = ctx_.check_writer(info.publication_handle, writers_, household);
      if (check == WriterCheck::kAllowed) {
        on_sample_(std::move(data));
      } else if (n_refused_++ == 0) {  // once per reader: a flood must not flood the log
        spdlog::warn(
            "{}: dropped a sample from a writer {}", name_,
            check == WriterCheck::kRoleMayNotWrite
                ? "whose role may not write it"
                : fmt::format("whose certificate does not name household '{}'", *household));
      }
      data = Data();
    }
  }

  ServiceContext& ctx_;
  const char* name_;
  RoleSet writers_;
  std::uint64_t n_refused_ = 0;  // listener thread only
  Callback on_sample_;
  eprosima::fastdds::dds::DataReader* reader_ = nullptr;
};

}  // namespace streak::dds
