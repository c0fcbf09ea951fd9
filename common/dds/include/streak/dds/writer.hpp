// SPDX-License-Identifier: Apache-2.0
// Writer<T>: a DataWriter on a topic of the table, with the topic's QoS. write() waits while a
// KEEP_ALL history is full (readers have not acknowledged yet) instead of dropping the sample.
#pragma once

#include <chrono>
#include <memory>
#include <thread>

#include <fastdds/dds/publisher/DataWriter.hpp>

#include "streak/dds/context.hpp"

namespace streak::dds {

template <class TypeSupportT>
class Writer {
 public:
  using Data = typename TypeSupportT::type;

  static Result<std::unique_ptr<Writer>> create(ServiceContext& ctx,
                                                const TopicDef<TypeSupportT>& def) {
    auto topic = ctx.topic(def);
    if (!topic) return topic.error();
    auto* writer = ctx.publisher()->create_datawriter(*topic, writer_qos(def.qos));
    if (writer == nullptr) {
      return make_error(ErrorCode::kDds, "cannot create writer on {}{}", def.name,
                        denial_hint(ctx.security(), "publish"));
    }
    return std::unique_ptr<Writer>(new Writer(ctx, writer, def.name));
  }

  ~Writer() { ctx_.publisher()->delete_datawriter(writer_); }
  Writer(const Writer&) = delete;
  Writer& operator=(const Writer&) = delete;

  // Publishes one sample. A full history blocks each attempt for max_blocking_time; we retry for
  // up to `patience` so a slow reader slows the writer down rather than losing data.
  Status write(const Data& data, std::chrono::seconds patience = std::chrono::seconds(60)) {
    const auto deadline = std::chrono::steady_clock::now() + patience;
    while (!writer_->write(const_cast<Data*>(&data))) {
      if (std::chrono::steady_clock::now() > deadline) {
        return make_error(ErrorCode::kDds,
                          "{}: write timed out after {} s (no reader acknowledges)", name_,
                          patience.count());
      }
    }
    return ok_status();
  }

  // Number of matched readers right now.
  int matched() const {
    eprosima::fastdds::dds::PublicationMatchedStatus status;
    writer_->get_publication_matched_status(status);
    return status.current_count;
  }

  // Waits until at least n readers matched; false on timeout.
  bool wait_for_readers(int n, std::chrono::milliseconds timeout) const {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (matched() < n) {
      if (std::chrono::steady_clock::now() > deadline) return false;
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return true;
  }

  // Waits until every matched reader acknowledged everything written (end of a stream).
  bool wait_for_acknowledgments(std::chrono::milliseconds timeout) {
    const auto secs = std::chrono::duration_cast<std::chrono::seconds>(timeout);
    const auto nanos = std::chrono::duration_cast<std::chrono::nanoseconds>(timeout - secs);
    return writer_->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(
               static_cast<std::int32_t>(secs.count()),
               static_cast<std::uint32_t>(nanos.count()))) == ReturnCode_t::RETCODE_OK;
  }

  const char* topic_name() const { return name_; }

 private:
  Writer(ServiceContext& ctx, eprosima::fastdds::dds::DataWriter* writer, const char* name)
      : ctx_(ctx), writer_(writer), name_(name) {}

  ServiceContext& ctx_;
  eprosima::fastdds::dds::DataWriter* writer_;
  const char* name_;
};

}  // namespace streak::dds
