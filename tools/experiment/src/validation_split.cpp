// SPDX-License-Identifier: Apache-2.0
// The validation split (see validation_split.hpp).
#include "streak/experiment/validation_split.hpp"

#include <iterator>

#include <fmt/format.h>

namespace streak::experiment {

Result<scene::Household> validation_split(scene::Household household,
                                          std::int32_t n_validation_days) {
  const auto n_train = static_cast<std::int32_t>(household.train.size());
  if (n_validation_days < 0 || n_validation_days >= n_train) {
    return make_error(ErrorCode::kConfig,
                      "--validation-days {}: {} has {} training days; the split needs 0 <= N < "
                      "{} (at least one day must stay for training)",
                      n_validation_days, household.name, n_train, n_train);
  }
  if (n_validation_days == 0) return household;
  const auto first_validation = household.train.end() - n_validation_days;
  household.test.assign(std::make_move_iterator(first_validation),
                        std::make_move_iterator(household.train.end()));
  household.train.erase(first_validation, household.train.end());
  return household;
}

Status apply_validation_split(scene::Dataset& dataset, std::int32_t n_validation_days) {
  for (scene::Household& household : dataset.households) {
    auto split = validation_split(std::move(household), n_validation_days);
    if (!split) return split.error();
    household = std::move(*split);
  }
  return ok_status();
}

void record_validation_split(nlohmann::json& settings, std::int32_t n_validation_days) {
  if (n_validation_days > 0) settings["validation_days"] = n_validation_days;
}

std::int32_t recorded_validation_days(const nlohmann::json& settings) {
  return settings.is_object() ? settings.value("validation_days", 0) : 0;
}

std::string evaluation_days_name(std::int32_t n_validation_days) {
  if (n_validation_days == 0) return "test days";
  if (n_validation_days == 1) return "last training day";
  return fmt::format("last {} training days", n_validation_days);
}

}  // namespace streak::experiment
