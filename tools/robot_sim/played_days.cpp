// SPDX-License-Identifier: Apache-2.0
// Selecting and validating the days a household plays.
#include "played_days.hpp"

#include <algorithm>

namespace streak::robot_sim {

Result<DaySelection> parse_day_selection(std::string_view text) {
  if (text == "train") return DaySelection::kTrain;
  if (text == "test") return DaySelection::kTest;
  if (text == "all") return DaySelection::kAll;
  return make_error(ErrorCode::kConfig, "--days '{}' is not train, test or all", text);
}

Result<std::vector<scene::DayLog>> load_played_days(const scene::DatasetSource& source,
                                                    const std::string& household,
                                                    DaySelection selection, std::int32_t max_days) {
  auto nodes = source.household_nodes(household);
  if (!nodes) return nodes.error();
  auto logs = source.day_logs(household, *nodes);
  if (!logs) return logs.error();
  const auto unplayed = [selection](const scene::DayLog& log) {
    return (selection == DaySelection::kTrain && log.split != scene::Split::kTrain) ||
           (selection == DaySelection::kTest && log.split != scene::Split::kTest);
  };
  std::erase_if(*logs, unplayed);
  if (max_days > 0 && logs->size() > static_cast<std::size_t>(max_days)) {
    logs->resize(static_cast<std::size_t>(max_days));
  }
  for (const scene::DayLog& log : *logs) {
    if (auto day = scene::assemble_day(log, source.vocabulary(), *nodes); !day) return day.error();
  }
  return logs;
}

}  // namespace streak::robot_sim
