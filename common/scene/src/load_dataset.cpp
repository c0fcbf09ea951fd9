// SPDX-License-Identifier: Apache-2.0
// load_dataset: every household's days assembled into samples, checked against days.csv for the
// compact form.
#include "streak/scene/dataset.hpp"
#include "streak/scene/delta.hpp"
#include "streak/scene/event_log.hpp"

namespace streak::scene {
namespace {

// days.csv's own counts must agree with what the log gives.
Status check_day_records(const std::filesystem::path& days_csv, const std::vector<Day>& days) {
  auto records = read_day_records(days_csv);
  if (!records) return records.error();
  for (std::size_t i = 0; i < days.size(); ++i) {
    const DayRecord& record = (*records)[i];
    const Day& day = days[i];
    const auto n_samples = static_cast<std::int32_t>(day.samples.size());
    if (record.n_samples != n_samples || record.n_moves != day.n_moves) {
      return make_error(
          ErrorCode::kValidation, "{}:{}: says {} samples and {} moves, the log gives {} and {}",
          days_csv.string(), record.line, record.n_samples, record.n_moves, n_samples, day.n_moves);
    }
  }
  return ok_status();
}

Result<Household> load_household(const DatasetSource& source, const std::string& name,
                                 double dt_min) {
  auto nodes = source.household_nodes(name);
  if (!nodes) return nodes.error();
  auto logs = source.day_logs(name, *nodes);
  if (!logs) return logs.error();
  Household household;
  household.name = name;
  household.nodes = std::move(*nodes);
  std::vector<Day> days;
  for (const DayLog& log : *logs) {
    auto day = assemble_day(log, source.vocabulary(), household.nodes, dt_min);
    if (!day) return day.error();
    days.push_back(std::move(*day));
  }
  if (source.form() == DatasetForm::kCompact && dt_min == kDefaultDtMin) {
    if (auto checked = check_day_records(source.root() / name / "days.csv", days); !checked) {
      return checked.error();
    }
  }
  for (Day& day : days) {
    (day.split == Split::kTrain ? household.train : household.test).push_back(std::move(day));
  }
  if (household.train.empty()) {
    return make_error(ErrorCode::kValidation, "{}: household has no training days", name);
  }
  household.home = home_locations(household.train.front());
  return household;
}

}  // namespace

Result<Dataset> load_dataset(const std::filesystem::path& dir, const LoadOptions& options) {
  if (!(options.dt_min > 0.0)) {
    return make_error(ErrorCode::kConfig, "dt must be positive, got {}", options.dt_min);
  }
  auto source = DatasetSource::open(dir, options.form);
  if (!source) return source.error();
  Dataset dataset;
  dataset.form = source->form();
  for (const std::string& name : source->household_names()) {
    auto household = load_household(*source, name, options.dt_min);
    if (!household) return household.error();
    dataset.households.push_back(std::move(*household));
  }
  dataset.vocabulary = source->vocabulary();
  return dataset;
}

}  // namespace streak::scene
