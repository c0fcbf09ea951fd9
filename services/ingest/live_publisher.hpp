// SPDX-License-Identifier: Apache-2.0
// IngestService's live-mode sink, in its own header so that every file defining IngestService's
// members (and so its destructor) sees the complete type.
#pragma once

#include "ingest_service.hpp"

namespace streak::services {

// What LiveDays decides, published as the dataset mode publishes a day log.
class IngestService::LivePublisher : public scene::LiveSink {
 public:
  explicit LivePublisher(IngestService& ingest) : ingest_(ingest) {}

  Status begin_session(const std::string& household, std::int32_t planned_days) override {
    return ingest_.begin_session(household, static_cast<std::uint32_t>(planned_days), 0);
  }
  Status begin_day(std::int32_t day, double first_time_min) override {
    return ingest_.begin_day(scene::Split::kTrain, day, first_time_min);
  }
  Status row(const scene::Observation& row) override { return ingest_.publish_row(row); }
  Status advance(double time_min) override { return ingest_.advance_day(time_min); }
  Status end_day(double last_time_min) override { return ingest_.end_day(last_time_min); }
  Status end_session(std::int32_t n_days) override {
    ingest_.n_train_days_ = static_cast<std::uint32_t>(n_days);
    return ingest_.end_session();
  }
  void reject(const std::string& source, const std::string& reason) override {
    // A replay meets again what was rejected before; it is reported once.
    if (ingest_.sends_next()) {
      ingest_.status_->reject(dds::topics::kRawObservations.name, source, reason);
    }
  }

 private:
  IngestService& ingest_;
};

}  // namespace streak::services
