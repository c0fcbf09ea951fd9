// SPDX-License-Identifier: Apache-2.0
// ScoreReport: the online scores streak-predict published during a run (streak/predict/scores),
// shown at its end as one row per day in the order the days were scored (a day answered by two
// model versions gets one row with their counts summed) and as a plot of Moved Correct per day
// over the run, each point coloured by the model version that scored most of the day's ticks,
// with a vertical line where a new version takes over.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <mutex>
#include <string>
#include <tuple>
#include <vector>

#include <streak/msg/score.h>

#include "streak/eval/evaluation.hpp"

namespace streak::launch {

class ScoreReport {
 public:
  // Thread-safe. A score received again (a restarted predictor republishes the day it was
  // closing) replaces the earlier copy.
  void add(const msg::DayScore& score);

  std::size_t n_days() const;
  // A Markdown table: day, household, model version(s), ticks scored, Moved Correct / Wrong /
  // Missed % and Unmoved Correct % at lookahead 0 (dt ahead); "no day scored" when empty. Days
  // are "train N" / "test N", or with live "day N" (a live day has no split).
  std::string table(bool live = false) const;
  // The plot's data (run day, Moved Correct %, version) and gnuplot script.
  std::string plot_data(bool live = false) const;
  std::string plot_script() const;
  // Writes day_scores.dat, day_scores.gp and, through gnuplot, day_scores.png into dir; false
  // (with a warning) when they cannot be written or gnuplot fails.
  bool write_plot(const std::filesystem::path& dir, bool live = false) const;

 private:
  // One day of the run, its scores by model version.
  struct Day {
    std::string household;
    int split = 0;
    std::int32_t day = 0;
    std::map<std::uint32_t, msg::DayScore> by_version;
  };
  using Key = std::tuple<std::string, int, std::int32_t>;  // household, split, day

  static std::string day_name(const Day& day, bool live, const char* separator);
  // Lookahead 0 summed over the day's versions, and the version with most ticks.
  static eval::OutcomeCounts first_lookahead(const Day& day);
  static std::uint32_t main_version(const Day& day);

  mutable std::mutex mutex_;
  std::vector<Day> days_;  // in the order first scored
  std::map<Key, std::size_t> index_of_;
};

}  // namespace streak::launch
