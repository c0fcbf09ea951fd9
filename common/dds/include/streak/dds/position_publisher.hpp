// SPDX-License-Identifier: Apache-2.0
// PositionPublisher: a consumer's place in the stream it reads (streak/<consumer>/position: the
// graph's in ingest's stream, the buffer's and predict's in the graph's). Its producer reads it
// to bound how far it runs ahead and where to resend from after a restart.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <utility>

#include "streak/dds/writer.hpp"

namespace streak::dds {

class PositionPublisher {
 public:
  using Topic = TopicDef<msg::StreamPositionPubSubType>;

  // consumer: "graph", "buffer" or "predict"; run_id: new at every start (0: not told).
  PositionPublisher(std::unique_ptr<Writer<msg::StreamPositionPubSubType>> writer,
                    std::string consumer, std::uint64_t run_id)
      : writer_(std::move(writer)), consumer_(std::move(consumer)), run_id_(run_id) {}

  // Every seq below next_seq is done; session and household where the consumer is then (-1 and
  // "" before its first session).
  Status publish(std::uint64_t next_seq, std::int32_t session = -1,
                 const std::string& household = {}) {
    msg::StreamPosition position;
    position.consumer(consumer_);
    position.run_id(run_id_);
    position.next_seq(next_seq);
    position.session(session);
    position.household(household);
    return writer_->write(position);
  }

  Writer<msg::StreamPositionPubSubType>& writer() { return *writer_; }

 private:
  std::unique_ptr<Writer<msg::StreamPositionPubSubType>> writer_;
  std::string consumer_;
  std::uint64_t run_id_;
};

}  // namespace streak::dds
