// SPDX-License-Identifier: Apache-2.0
// Which of a household's days the robot plays (--days, --max-days), read from a dataset in either
// form and checked by the scene layer's assemble_day: the simulator plays only valid days.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "streak/core/result.hpp"
#include "streak/scene/dataset.hpp"

namespace streak::robot_sim {

enum class DaySelection : std::uint8_t { kTrain, kTest, kAll };

// "train", "test", "all"; kConfig for anything else.
Result<DaySelection> parse_day_selection(std::string_view text);

// The household's days of `selection` (all: training days, then test days), each in day order,
// the first max_days of them (0: all). Errors are the reader's or assemble_day's, naming the file
// and row.
Result<std::vector<scene::DayLog>> load_played_days(const scene::DatasetSource& source,
                                                    const std::string& household,
                                                    DaySelection selection, std::int32_t max_days);

}  // namespace streak::robot_sim
