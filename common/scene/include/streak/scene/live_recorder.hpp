// SPDX-License-Identifier: Apache-2.0
// LiveRecorder: a LiveSink that keeps what LiveDays decides as learning sessions of day logs, the
// offline side of the live pipeline: assemble_day() on its logs gives exactly the samples the
// graph service makes from ingest's published stream (the grid advances change when ticks are
// final, not what they are), so tests and the offline runner get the live days without DDS.
#pragma once

#include <string>
#include <vector>

#include "streak/scene/day_log.hpp"
#include "streak/scene/live_days.hpp"

namespace streak::scene {

struct LiveSession {
  std::string household;
  std::vector<DayLog> days;  // split kTrain, index = the household's live day number
  bool closed = false;       // end_session came (it trains); else still open
};

class LiveRecorder : public LiveSink {
 public:
  Status begin_session(const std::string& household, std::int32_t planned_days) override;
  Status begin_day(std::int32_t day, double first_time_min) override;
  Status row(const Observation& row) override;
  Status advance(double time_min) override;
  Status end_day(double last_time_min) override;
  Status end_session(std::int32_t n_days) override;
  void reject(const std::string& source, const std::string& reason) override;

  const std::vector<LiveSession>& sessions() const { return sessions_; }
  // The last day of the last session is still open (its log has the rows so far, no end).
  bool day_open() const { return day_open_; }
  // "source: reason" of every rejected report.
  const std::vector<std::string>& rejects() const { return rejects_; }

 private:
  // kState unless a day is open (the sink's call order was broken).
  Result<DayLog*> open_day(const char* call);

  std::vector<LiveSession> sessions_;
  std::vector<std::string> rejects_;
  bool day_open_ = false;
};

}  // namespace streak::scene
