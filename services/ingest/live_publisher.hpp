// SPDX-License-Identifier: Apache-2.0
// IngestService's live-mode sink, in its own header so that every file defining IngestService's
// members (and so its destructor) sees the complete type.
#pragma once

#include <chrono>
#include <deque>
#include <functional>

#include <spdlog/spdlog.h>

#include "ingest_service.hpp"
#include "streak/dds/model_version.hpp"

namespace streak::services {

// What LiveDays decides, published as the dataset mode publishes a day log. With --await-model
// the stream holds at each session's end until that session's model is out: what LiveDays
// decides meanwhile (the robot's input is still logged and used) waits here in order, so the
// next day is predicted by the model that learned the session before it, as on a robot whose
// night is long enough to train.
class IngestService::LivePublisher : public scene::LiveSink {
 public:
  explicit LivePublisher(IngestService& ingest) : ingest_(ingest) {}

  Status begin_session(const std::string& household, std::int32_t planned_days) override {
    return deliver([this, household, planned_days] {
      return ingest_.begin_session(household, static_cast<std::uint32_t>(planned_days), 0);
    });
  }
  Status begin_day(std::int32_t day, double first_time_min) override {
    return deliver([this, day, first_time_min] {
      return ingest_.begin_day(scene::Split::kTrain, day, first_time_min);
    });
  }
  Status row(const scene::Observation& row) override {
    return deliver([this, row] { return ingest_.publish_row(row); });
  }
  Status advance(double time_min) override {
    return deliver([this, time_min] { return ingest_.advance_day(time_min); });
  }
  Status end_day(double last_time_min) override {
    return deliver([this, last_time_min] { return ingest_.end_day(last_time_min); });
  }
  Status end_session(std::int32_t n_days) override {
    return deliver([this, n_days] {
      ingest_.n_train_days_ = static_cast<std::uint32_t>(n_days);
      if (Status ended = ingest_.end_session(); !ended) return ended;
      if (ingest_.config_.await_model) {
        awaited_model_ = static_cast<std::uint32_t>(dds::model_version_for(ingest_.session_));
        held_since_ = std::chrono::steady_clock::now();
      }
      return ok_status();
    });
  }
  void reject(const std::string& source, const std::string& reason) override {
    // A replay meets again what was rejected before; it is reported once.
    if (ingest_.sends_next()) {
      ingest_.status_->reject(dds::topics::kRawObservations.name, source, reason);
    }
  }

  // Publishes what waited once the awaited model is out (or await_timeout_s passed: a live
  // stream does not stop for good for a trainer that is down), up to the next session's end.
  Status release() {
    if (held_.empty()) return ok_status();
    if (holding()) {
      if (std::chrono::steady_clock::now() - held_since_ <
          std::chrono::duration<double>(ingest_.config_.await_timeout_s)) {
        return ok_status();
      }
      spdlog::warn("ingest: no model version {} after {} s; streaming on without it",
                   awaited_model_, ingest_.config_.await_timeout_s);
      awaited_model_ = 0;
    } else {
      spdlog::info("ingest: model version {} is out; streaming the {} items held for it",
                   awaited_model_, held_.size());
    }
    while (!held_.empty() && !holding()) {
      std::function<Status()> next = std::move(held_.front());
      held_.pop_front();
      if (Status done = next(); !done) return done;
    }
    return ok_status();
  }
  std::size_t n_held() const { return held_.size(); }

 private:
  bool holding() const { return awaited_model_ > ingest_.newest_model_; }

  Status deliver(std::function<Status()> publish) {
    if (held_.empty() && !holding()) return publish();
    if (held_.empty()) {
      spdlog::info("ingest: session {} is out; holding the stream for model version {}",
                   ingest_.session_, awaited_model_);
    }
    held_.push_back(std::move(publish));
    return ok_status();
  }

  IngestService& ingest_;
  std::uint32_t awaited_model_ = 0;  // 0: none
  std::chrono::steady_clock::time_point held_since_;
  std::deque<std::function<Status()>> held_;
};

}  // namespace streak::services
