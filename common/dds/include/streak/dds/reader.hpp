// SPDX-License-Identifier: Apache-2.0
// Reader<T>: a DataReader on a topic of the table, with the topic's QoS, handing every valid
// sample to a callback on Fast DDS's listener thread. Services keep that callback short: they
// push into their Inbox and do the work on their own thread.
#pragma once

#include <functional>
#include <memory>

#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>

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
    std::unique_ptr<Reader> self(new Reader(ctx, std::move(on_sample)));
    self->reader_ = ctx.subscriber()->create_datareader(*topic, reader_qos(def.qos), self.get());
    if (self->reader_ == nullptr) {
      return make_error(ErrorCode::kDds, "cannot create reader on {}", def.name);
    }
    return self;
  }

  ~Reader() override {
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
  Reader(ServiceContext& ctx, Callback on_sample) : ctx_(ctx), on_sample_(std::move(on_sample)) {}

  void on_data_available(eprosima::fastdds::dds::DataReader* reader) override {
    Data data;
    eprosima::fastdds::dds::SampleInfo info;
    while (reader->take_next_sample(&data, &info) == ReturnCode_t::RETCODE_OK) {
      if (info.valid_data) on_sample_(std::move(data));
      data = Data();
    }
  }

  ServiceContext& ctx_;
  Callback on_sample_;
  eprosima::fastdds::dds::DataReader* reader_ = nullptr;
};

}  // namespace streak::dds
