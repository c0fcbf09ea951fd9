// SPDX-License-Identifier: Apache-2.0
// A DayLog run through the DayAssembler: the one batch path from rows to samples.
#include "streak/scene/day_log.hpp"

namespace streak::scene {

std::string DayLog::where(std::size_t row) const {
  if (row >= origins.size()) return source;
  return origins_are_graphs ? fmt::format("{}: graph {}", source, origins[row])
                            : fmt::format("{}:{}", source, origins[row]);
}

Result<Day> assemble_day(const DayLog& log, const Vocabulary& vocabulary,
                         const HouseholdNodes& household, double dt_min) {
  DayAssembler assembler(vocabulary, household, log.first_time_min, dt_min);
  Day day;
  day.split = log.split;
  day.index = log.index;
  day.first_time_min = log.first_time_min;
  day.last_time_min = log.last_time_min;
  const auto take = [&day](AssembledSteps&& steps) {
    for (Sample& sample : steps.samples) day.samples.push_back(std::move(sample));
  };
  for (std::size_t row = 0; row < log.observations.size(); ++row) {
    auto steps = assembler.add(log.observations[row]);
    if (!steps) {
      return make_error(steps.error().code, "{}: {}", log.where(row), steps.error().message);
    }
    take(std::move(*steps));
  }
  auto steps = assembler.finish(log.last_time_min);
  if (!steps) {
    return make_error(steps.error().code, "{}: end of day: {}", log.source, steps.error().message);
  }
  take(std::move(*steps));
  day.first_state = assembler.first_state();
  day.n_moves = assembler.n_moves();
  return day;
}

}  // namespace streak::scene
