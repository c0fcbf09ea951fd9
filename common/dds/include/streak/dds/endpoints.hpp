// SPDX-License-Identifier: Apache-2.0
// Endpoints: what every service's create() and run() share around its own logic. One call
// creates each reader or writer (a reader straight into the service's Inbox, or with its own
// callback), the status reporter and the stream-position publisher; the first failure is kept
// and the later calls do nothing, so create() checks once. At shutdown drain() waits, within one
// bound for all of them, until every matched reader acknowledged everything the writers wrote,
// and logs the writers it gave up on.
#pragma once

#include <chrono>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "streak/dds/inbox.hpp"
#include "streak/dds/position_publisher.hpp"
#include "streak/dds/reader.hpp"
#include "streak/dds/status_reporter.hpp"
#include "streak/dds/writer.hpp"

namespace streak::dds {

// How long a stopping service waits for its readers' acknowledgments, for all its writers.
inline constexpr std::chrono::seconds kAcknowledgmentBound{30};

class Endpoints {
 public:
  Endpoints(ServiceContext& ctx, std::string service) : ctx_(ctx), service_(std::move(service)) {}
  Endpoints(const Endpoints&) = delete;
  Endpoints& operator=(const Endpoints&) = delete;

  const std::string& service() const { return service_; }

  // out = a writer on def; drain() waits for it, in the order of these calls.
  template <class T>
  void writer(const TopicDef<T>& def, std::unique_ptr<Writer<T>>& out) {
    if (!status_) return;
    auto made = Writer<T>::create(ctx_, def);
    if (!made) {
      status_ = made.error();
      return;
    }
    out = std::move(*made);
    Writer<T>* writer = out.get();
    drains_.push_back({def.name, [writer](std::chrono::milliseconds bound) {
                         return writer->wait_for_acknowledgments(bound);
                       }});
  }

  // out = a reader on def that hands each sample to on_sample (on the listener thread).
  template <class T>
  void reader(const TopicDef<T>& def, std::unique_ptr<Reader<T>>& out,
              typename Reader<T>::Callback on_sample) {
    if (!status_) return;
    auto made = Reader<T>::create(ctx_, def, std::move(on_sample));
    if (!made) {
      status_ = made.error();
      return;
    }
    out = std::move(*made);
  }

  // out = a reader on def that pushes each sample into inbox.
  template <class T, class Item>
  void reader(const TopicDef<T>& def, std::unique_ptr<Reader<T>>& out, Inbox<Item>& inbox) {
    reader(def, out, [&inbox](typename T::type&& sample) { inbox.push(std::move(sample)); });
  }

  // out = the publisher of this service's position on def (a writer; drained like the others).
  void position_publisher(const PositionPublisher::Topic& def, std::uint64_t run_id,
                          std::unique_ptr<PositionPublisher>& out) {
    std::unique_ptr<Writer<msg::StreamPositionPubSubType>> position;
    writer(def, position);
    if (position) out = std::make_unique<PositionPublisher>(std::move(position), service_, run_id);
  }

  // out = the service's status reporter (named service()).
  void status_reporter(std::unique_ptr<StatusReporter>& out) {
    if (!status_) return;
    auto made = StatusReporter::create(ctx_, service_);
    if (!made) {
      status_ = made.error();
      return;
    }
    out = std::move(*made);
  }

  // The first failure of the calls above (ok when they all succeeded).
  const Status& status() const { return status_; }

  // Waits for the acknowledgments of every writer made here, kAcknowledgmentBound for all;
  // false (each one logged) when some readers had not acknowledged by then.
  bool drain(std::chrono::milliseconds bound = kAcknowledgmentBound) const;

 private:
  struct Drain {
    const char* topic;
    std::function<bool(std::chrono::milliseconds)> wait;
  };

  ServiceContext& ctx_;
  std::string service_;
  Status status_ = ok_status();
  std::vector<Drain> drains_;
};

}  // namespace streak::dds
