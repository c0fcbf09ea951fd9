// SPDX-License-Identifier: Apache-2.0
// report.md: the paper's Tables I-V laid out like the paper's, each cell "ours (paper)", plus the
// raw counts, every horizon, the buffer contents and the figures; and the merged results.json.
// With several seeds (OUT/seed_<s>/) each cell of ours is the mean ± sd over the seeds that
// completed it, and every seed also gets its single-seed report in OUT/seed_<s>/.
#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <set>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <spdlog/spdlog.h>

#include "io.hpp"
#include "paper.hpp"
#include "report_data.hpp"
#include "streak/experiment/experiment.hpp"
#include "streak/experiment/stats.hpp"
#include "streak/experiment/validation_split.hpp"
#include "streak/learn/buffer_quota.hpp"

namespace streak::experiment {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using Values = std::vector<double>;  // one cell: a value per seed that has it

std::string pct(double value) { return fmt::format("{:.2f}", value); }

// One cell of ours: the value (single-seed layout), else mean ± sd over the seeds that have it,
// with [n=k] when that is fewer than the run's seeds; "–" when none has it.
std::string ours(const ReportData& data, const Values& values, int decimals = 2) {
  return format_mean_sd(values, data.multi_seed() ? data.seeds.size() : 1, decimals);
}

// Raw counts: integers for one seed, one decimal for a mean.
std::string count(const ReportData& data, const Values& values) {
  return ours(data, values, data.multi_seed() ? 1 : 0);
}

std::string cell(const ReportData& data, const Values& values, std::optional<double> paper) {
  std::string text = ours(data, values);
  if (paper) text += fmt::format(" ({})", pct(*paper));
  return text;
}

// A table cell: a '|' inside it (|D_k|) is escaped so the table keeps its columns.
std::string escape_cell(const std::string& text) {
  std::string out;
  for (const char c : text) {
    if (c == '|') out += '\\';
    out += c;
  }
  return out;
}

std::string row(const std::vector<std::string>& cells) {
  std::string text = "|";
  for (const std::string& c : cells) {
    text += ' ';
    text += escape_cell(c);
    text += " |";
  }
  text += '\n';
  return text;
}

std::string header_row(const std::vector<std::string>& columns) {
  std::string rule = "|";
  for (std::size_t i = 0; i < columns.size(); ++i) rule += "---|";
  rule += '\n';
  return row(columns) + rule;
}

std::size_t n_sessions(const ReportData& data) { return data.households.size(); }

std::string session_label(std::size_t k) { return fmt::format("LS{}", k); }

std::string household_label(const ReportData& data, std::size_t j) {
  return fmt::format("D{} ({})", j, j < data.households.size() ? data.households[j] : "?");
}

std::optional<double> paper_value(const std::optional<std::array<double, 5>>& paper_row,
                                  std::size_t i) {
  if (!paper_row || i >= paper_row->size()) return std::nullopt;
  return (*paper_row)[i];
}

// Which days the numbers are on, from every settings document (strategies per seed, baselines).
std::string evaluation_days_section(const ReportData& data) {
  std::map<std::int32_t, std::vector<std::string>> by_split;
  for (const auto& [name, runs] : data.strategies) {
    for (const SeedResults& run : runs) {
      by_split[recorded_validation_days(run.doc.value("settings", json()))].push_back(
          run.seed.empty() ? name : run.seed + "/" + name);
    }
  }
  if (!data.baselines.is_null()) {
    by_split[recorded_validation_days(data.baselines.value("settings", json()))].push_back(
        "baselines");
  }
  if (by_split.size() > 1) {
    std::vector<std::string> parts;
    for (const auto& [n, who] : by_split) {
      parts.push_back(
          fmt::format("{} on each household's {}", fmt::join(who, ", "), evaluation_days_name(n)));
    }
    return fmt::format(
        "**Evaluation days: MIXED.** These results were scored on different days and must not be "
        "compared: {}.\n\n",
        fmt::join(parts, "; "));
  }
  const std::int32_t n = by_split.empty() ? 0 : by_split.begin()->first;
  if (n == 0) return "**Evaluation days: TEST** (each household's test days).\n\n";
  return fmt::format(
      "**Evaluation days: VALIDATION** (each household's {}, trained on the days before; the "
      "test days were dropped on loading). The paper's numbers are on the test days.\n\n",
      evaluation_days_name(n));
}

std::string seeds_section(const ReportData& data) {
  if (!data.multi_seed()) return "";
  return fmt::format(
      "**Mean ± sd over {} seed{}** ({}). sd is the sample standard deviation (n - 1 in the "
      "denominator); [n=k] marks a cell over fewer seeds (the others have not got that far). The "
      "baselines are seed-free and computed once. Each seed's own report, with its raw counts: "
      "`seed_<s>/report.md`.\n\n",
      data.seeds.size(), data.seeds.size() == 1 ? "" : "s", fmt::join(data.seeds, ", "));
}

// Keys other than the seed whose values differ between a strategy's seeds (or that only some
// seeds have).
std::vector<std::string> settings_differing_between_seeds(const std::vector<SeedResults>& runs) {
  std::set<std::string> keys;
  const json& first = runs.front().doc.at("settings");
  for (const SeedResults& run : runs) {
    const json& s = run.doc.at("settings");
    for (const json* doc : {&first, &s}) {
      for (const auto& [key, value] : doc->items()) {
        if (key != "seed" && first.value(key, json()) != s.value(key, json())) keys.insert(key);
      }
    }
  }
  return {keys.begin(), keys.end()};
}

// Settings line of each strategy that ran.
std::string settings_section(const ReportData& data) {
  std::string text = "## Settings\n\n";
  text += fmt::format(
      "Tables use horizon delta = {} min (lookahead index {}); every lookahead "
      "0-11 is in results.json. Sessions in order: ",
      data.horizon_min, data.lookahead);
  for (std::size_t k = 0; k < data.households.size(); ++k) {
    text +=
        fmt::format("{}{} = {} ({} samples)", k ? ", " : "", session_label(k), data.households[k],
                    k < data.session_sizes.size() ? data.session_sizes[k] : 0);
  }
  text += ".\n\n";
  for (const auto& [name, runs] : data.strategies) {
    const json& s = runs.front().doc.at("settings");
    std::string done;
    std::string seeds;
    if (data.multi_seed()) {
      std::vector<std::string> per_seed;
      std::vector<std::string> seed_values;
      for (const SeedResults& run : runs) {
        per_seed.push_back(fmt::format("{} {}", run.seed, run.doc.at("sessions").size()));
        seed_values.push_back(run.doc.at("settings").value("seed", json()).dump());
      }
      done = fmt::format("sessions done of {}: {}", n_sessions(data), fmt::join(per_seed, ", "));
      seeds = fmt::format("seeds {}", fmt::join(seed_values, ", "));
    } else {
      done = fmt::format("{} of {} sessions done", runs.front().doc.at("sessions").size(),
                         n_sessions(data));
      seeds = fmt::format("seed {}", s.value("seed", 0));
    }
    text += fmt::format("- {}: {}, {} epochs, Adam lr {}, batch 1, {}", name, done,
                        s.value("n_epochs", 0), s.value("learning_rate", 0.0), seeds);
    if (s.contains("lambda")) {
      text += fmt::format(", lambda {}, Fisher {}, beta {}, buffer rule {}", s.value("lambda", 0.0),
                          s.value("fisher_mode", std::string("?")), s.value("beta", 0.0),
                          s.value("buffer_rule", std::string("?")));
      if (s.contains("gamma")) text += fmt::format(", gamma {}", s.value("gamma", 0.0));
    }
    if (s.contains("joint_shuffle")) {
      text += fmt::format(
          ", shuffle every {}",
          s.value("joint_shuffle", std::string("epoch")) == "once" ? "session" : "epoch");
    }
    if (s.value("n_epochs", 0) != 50) text += " (**not the paper's 50 epochs**)";
    if (data.multi_seed()) {
      const std::vector<std::string> differing = settings_differing_between_seeds(runs);
      if (!differing.empty()) {
        text +=
            fmt::format(" (**settings differ between the seeds: {}**)", fmt::join(differing, ", "));
      }
    }
    text += "\n";
  }
  return text + "\n";
}

// Per seed: the five mean percentages and the five summed counts after session k.
struct SeedsOutcome {
  std::array<Values, 5> mean_percent;
  std::array<Values, 5> total;  // correct, wrong, missed, fp, tn
  Values moved;
  Values unmoved;
};

SeedsOutcome seeds_outcome(const std::vector<SeedResults>& runs, std::size_t k,
                           std::size_t lookahead) {
  SeedsOutcome o;
  for (const SeedResults& run : runs) {
    const auto outcome = session_outcome(run.doc, k, lookahead);
    if (!outcome) continue;
    const Percentages mean = mean_percentages(outcome->per_household);
    for (std::size_t i = 0; i < 5; ++i) o.mean_percent[i].push_back(mean[i]);
    const eval::OutcomeCounts& t = outcome->total;
    const std::array<std::int64_t, 5> counts = {t.n_moved_correct, t.n_moved_wrong,
                                                t.n_moved_missed, t.n_unmoved_wrong,
                                                t.n_unmoved_correct};
    for (std::size_t i = 0; i < 5; ++i) o.total[i].push_back(static_cast<double>(counts[i]));
    o.moved.push_back(static_cast<double>(t.n_moved()));
    o.unmoved.push_back(static_cast<double>(t.n_unmoved()));
  }
  return o;
}

std::string table1(const ReportData& data) {
  std::string text = fmt::format(
      "## Table I: after the last session, mean over households (horizon {} min)\n\n"
      "Each cell: ours (paper); the paper's values are for HOMER (compare only a HOMER run). Mean "
      "of the per-household percentages over the households seen. "
      "Baselines are fitted on each household's own training days (no paper values: the STREAK "
      "paper does not report them).\n\n",
      data.horizon_min);
  text += header_row({"Method", "after", "Moved Correct", "Moved Wrong", "Moved Missed",
                      "Unmoved Correct", "Unmoved Wrong"});
  std::string raw = header_row({"Method", "correct", "wrong", "missed", "unmoved wrong (fp)",
                                "unmoved correct (tn)", "moved total", "unmoved total"});
  for (const std::string& name : ordered_strategies(data, {"finetuned", "joint", "streak"})) {
    const std::vector<SeedResults>& runs = data.strategies.at(name);
    const auto last = furthest_session(runs);
    if (!last) continue;
    const SeedsOutcome o = seeds_outcome(runs, *last, data.lookahead);
    const bool complete = *last + 1 == n_sessions(data);
    const auto paper_row = (complete && n_sessions(data) == 5) ? paper::table1(name) : std::nullopt;
    std::vector<std::string> cells = {
        display_name(name),
        fmt::format("{}{}", session_label(*last), complete ? "" : " (incomplete)")};
    for (std::size_t i = 0; i < 5; ++i) {
      cells.push_back(cell(data, o.mean_percent[i], paper_value(paper_row, i)));
    }
    text += row(cells);
    std::vector<std::string> raw_cells = {display_name(name)};
    for (const Values& total : o.total) raw_cells.push_back(count(data, total));
    raw_cells.push_back(count(data, o.moved));
    raw_cells.push_back(count(data, o.unmoved));
    raw += row(raw_cells);
  }
  for (const auto& [key, label] : kBaselineNames) {
    std::vector<Percentages> per_household;
    eval::OutcomeCounts total;
    for (const std::string& household : data.households) {
      if (const json* e = baseline_evaluation(data, household, key)) {
        const eval::OutcomeCounts counts = counts_at(*e, data.lookahead);
        per_household.push_back(percentages(counts));
        total += counts;
      }
    }
    if (per_household.empty()) continue;
    const Percentages mean = mean_percentages(per_household);
    std::vector<std::string> cells = {label, fmt::format("{} households", per_household.size())};
    for (double v : mean) cells.push_back(pct(v));
    text += row(cells);
    raw += row({label, std::to_string(total.n_moved_correct), std::to_string(total.n_moved_wrong),
                std::to_string(total.n_moved_missed), std::to_string(total.n_unmoved_wrong),
                std::to_string(total.n_unmoved_correct), std::to_string(total.n_moved()),
                std::to_string(total.n_unmoved())});
  }
  text += "\nRaw counts behind Table I (summed over the same households; nodes x test steps):\n\n";
  return text + raw + "\n";
}

// Per seed (by name), the mean Moved Correct over the households after session k.
std::map<std::string, double> seed_moved_correct(const std::vector<SeedResults>& runs,
                                                 std::size_t k, std::size_t lookahead) {
  std::map<std::string, double> values;
  for (const SeedResults& run : runs) {
    if (const auto outcome = session_outcome(run.doc, k, lookahead)) {
      values[run.seed] = mean_percentages(outcome->per_household)[0];
    }
  }
  return values;
}

// STREAK against each other strategy after the last session, paired by seed.
std::string comparisons_section(const ReportData& data) {
  const auto streak = data.strategies.find("streak");
  if (!data.multi_seed() || streak == data.strategies.end() || n_sessions(data) == 0) return "";
  const std::size_t k = n_sessions(data) - 1;
  const auto streak_values = seed_moved_correct(streak->second, k, data.lookahead);
  std::string text = fmt::format(
      "## Paired comparisons after {} (Moved Correct, horizon {} min)\n\n"
      "A seed fixes the model initialisation and every order, so the runs of one seed are paired "
      "(common random numbers): the test is the paired t-test on the per-seed differences of the "
      "mean Moved Correct over the households (two-sided p, Student's t with n - 1 degrees of "
      "freedom), over the seeds both strategies completed.\n\n",
      session_label(k), data.horizon_min);
  text += header_row(
      {"comparison", "seeds", "mean difference", "sd of the differences", "paired t", "p"});
  bool any = false;
  for (const std::string& name : ordered_strategies(data, {"finetuned", "joint", "streak-paper"})) {
    if (name == "streak") continue;
    const auto theirs = seed_moved_correct(data.strategies.at(name), k, data.lookahead);
    std::vector<double> differences;
    std::vector<std::string> seeds;
    for (const auto& [seed, value] : streak_values) {
      if (const auto other = theirs.find(seed); other != theirs.end()) {
        differences.push_back(value - other->second);
        seeds.push_back(seed);
      }
    }
    if (differences.empty()) continue;
    const PairedTest test = paired_t_test(differences);
    const auto number = [](double v, int decimals) {
      return std::isfinite(v) ? fmt::format("{:.{}f}", v, decimals) : std::string("–");
    };
    text += row({fmt::format("{} − {}", display_name("streak"), display_name(name)),
                 fmt::format("{}", fmt::join(seeds, ", ")), number(test.mean_difference, 2),
                 number(test.sd_difference, 2), number(test.t, 2),
                 std::isfinite(test.p) ? fmt::format("{:.3g}", test.p) : std::string("–")});
    any = true;
  }
  return any ? text + "\n" : "";
}

// Moved Correct % (or the raw correct / moved counts) after LS_k on household j, per seed.
Values moved_correct(const std::vector<SeedResults>& runs, std::size_t k, std::size_t j,
                     std::size_t lookahead) {
  return over_seeds(runs, [&](const json& doc) -> std::optional<double> {
    const auto counts = matrix_counts(doc, k, j, lookahead);
    if (!counts) return std::nullopt;
    return counts->moved_correct_percent();
  });
}

Values raw_counts(const std::vector<SeedResults>& runs, std::size_t k, std::size_t j,
                  std::size_t lookahead, bool moved_total) {
  return over_seeds(runs, [&](const json& doc) -> std::optional<double> {
    const auto counts = matrix_counts(doc, k, j, lookahead);
    if (!counts) return std::nullopt;
    return static_cast<double>(moved_total ? counts->n_moved() : counts->n_moved_correct);
  });
}

bool has_session(const std::vector<SeedResults>& runs, std::size_t k) {
  for (const SeedResults& run : runs) {
    if (session_record(run.doc, k) != nullptr) return true;
  }
  return false;
}

std::string table2(const ReportData& data) {
  const std::vector<SeedResults>& runs = data.strategies.at("finetuned");
  std::string text =
      "## Table II: finetuned after LS_k (rows) on the test days of household j <= k (columns), "
      "Moved Correct %\n\nEach cell: ours (paper); raw \"correct / moved\" below.\n\n";
  std::vector<std::string> columns = {"Train"};
  for (std::size_t j = 0; j < n_sessions(data); ++j) columns.push_back(household_label(data, j));
  text += header_row(columns);
  std::string raw = header_row(columns);
  for (std::size_t k = 0; k < n_sessions(data); ++k) {
    if (!has_session(runs, k)) break;
    std::vector<std::string> cells = {fmt::format("Finetuned_{} on D{}", k, k)};
    std::vector<std::string> raw_cells = cells;
    for (std::size_t j = 0; j < n_sessions(data); ++j) {
      const Values values = j <= k ? moved_correct(runs, k, j, data.lookahead) : Values();
      if (values.empty()) {
        cells.push_back("-");
        raw_cells.push_back("-");
        continue;
      }
      const std::optional<double> paper =
          (k < 5 && j < 5) ? std::optional<double>(paper::kTable2Finetuned[k][j]) : std::nullopt;
      cells.push_back(cell(data, values, paper));
      raw_cells.push_back(fmt::format("{} / {}",
                                      count(data, raw_counts(runs, k, j, data.lookahead, false)),
                                      count(data, raw_counts(runs, k, j, data.lookahead, true))));
    }
    text += row(cells);
    raw += row(raw_cells);
  }
  return text + "\n" + raw + "\n";
}

std::string table3(const ReportData& data) {
  std::string text =
      "## Table III: Moved Correct % on the newest household D_k right after LS_k\n\n"
      "Each cell: ours (paper). Finetuned added for reference (paper: Table II's diagonal); the "
      "paper's STREAK numbers stand beside both streak and streak-paper.\n\n";
  std::vector<std::string> columns = {"Method"};
  for (std::size_t j = 0; j < n_sessions(data); ++j) columns.push_back(household_label(data, j));
  text += header_row(columns);
  for (const std::string& name : ordered_strategies(data, {"joint", "streak", "finetuned"})) {
    const std::vector<SeedResults>& runs = data.strategies.at(name);
    const auto paper_row = paper::table3(name);
    std::vector<std::string> cells = {display_name(name)};
    for (std::size_t k = 0; k < n_sessions(data); ++k) {
      const Values values = moved_correct(runs, k, k, data.lookahead);
      std::string text_cell = cell(data, values, paper_value(paper_row, k));
      if (!values.empty() && !data.multi_seed()) {
        text_cell +=
            fmt::format(" [{:.0f}/{:.0f}]", raw_counts(runs, k, k, data.lookahead, false)[0],
                        raw_counts(runs, k, k, data.lookahead, true)[0]);
      }
      cells.push_back(text_cell);
    }
    text += row(cells);
  }
  return text + (data.multi_seed() ? "\n" : "\nBrackets: raw correct / moved.\n") + "\n";
}

bool has_memory(const std::vector<SeedResults>& runs) {
  for (const SeedResults& run : runs) {
    for (const json& record : run.doc.at("sessions")) {
      if (record.contains("memory")) return true;
    }
  }
  return false;
}

// A per-seed sum over sessions 0..n-1, for the seeds that have all of them (a skipped session
// adds nothing).
template <class F>
Values seed_totals(const std::vector<SeedResults>& runs, std::size_t n, F per_record) {
  Values totals;
  for (const SeedResults& run : runs) {
    if (run.doc.at("sessions").size() < n) continue;
    double total = 0.0;
    for (std::size_t k = 0; k < n; ++k) {
      if (const json* record = session_record(run.doc, k)) total += per_record(*record);
    }
    totals.push_back(total);
  }
  return totals;
}

double train_minutes(const json& record) { return record.value("train_seconds", 0.0) / 60.0; }
double extra_minutes(const json& record) {
  return (record.value("fisher_seconds", 0.0) + record.value("curation_seconds", 0.0)) / 60.0;
}

std::string table4(const ReportData& data) {
  std::string text =
      "## Table IV: training time per session (minutes)\n\n"
      "Ours: wall time of the epoch loop (train_session) on this machine's CPU, one process per "
      "strategy; STREAK's Fisher and buffer rebuild listed separately. Paper: RTX 3080 GPU.";
  if (data.multi_seed()) text += " Totals over the seeds that completed the most sessions.";
  text += "\n\n";
  std::vector<std::string> columns = {"Method"};
  for (std::size_t k = 0; k < n_sessions(data); ++k) columns.push_back(session_label(k));
  columns.push_back("Total");
  columns.push_back("ms / step");
  text += header_row(columns);
  for (const std::string& name : ordered_strategies(data, {"joint", "streak", "finetuned"})) {
    const std::vector<SeedResults>& runs = data.strategies.at(name);
    std::vector<std::string> cells = {fmt::format("{} (ours, CPU)", display_name(name))};
    std::vector<std::string> extra = {
        fmt::format("{} Fisher + curation (ours)", display_name(name))};
    for (std::size_t k = 0; k < n_sessions(data); ++k) {
      const auto per_seed = [&](double (*f)(const json&)) {
        return over_seeds(runs, [&](const json& doc) -> std::optional<double> {
          const json* record = session_record(doc, k);
          if (record == nullptr) return std::nullopt;
          return f(*record);
        });
      };
      cells.push_back(ours(data, per_seed(train_minutes), 1));
      extra.push_back(ours(data, per_seed(extra_minutes), 2));
    }
    const std::size_t n_done = furthest_session(runs).value_or(0) + 1;
    const Values minutes = seed_totals(runs, n_done, train_minutes);
    const Values steps =
        seed_totals(runs, n_done, [](const json& r) { return r.value("n_steps", 0.0); });
    Values ms_per_step;
    for (std::size_t i = 0; i < minutes.size(); ++i) {
      if (steps[i] > 0) ms_per_step.push_back(minutes[i] * 60000.0 / steps[i]);
    }
    cells.push_back(ours(data, minutes, 1));
    cells.push_back(ours(data, ms_per_step, 3));
    text += row(cells);
    if (has_memory(runs)) {
      extra.push_back(ours(data, seed_totals(runs, n_done, extra_minutes), 2));
      extra.push_back("");
      text += row(extra);
    }
  }
  auto paper_row = [&](const char* label, const std::array<double, 5>& values, double total) {
    std::vector<std::string> cells = {label};
    for (std::size_t k = 0; k < n_sessions(data); ++k) {
      cells.push_back(k < 5 ? fmt::format("{:.1f}", values[k]) : "–");
    }
    cells.push_back(fmt::format("{:.1f}", total));
    cells.push_back("");
    return row(cells);
  };
  text += paper_row("Complete (paper, GPU)", paper::kTable4Complete, paper::kTable4CompleteTotal);
  text += paper_row("STREAK (paper, GPU)", paper::kTable4Streak, paper::kTable4StreakTotal);
  return text + "\n";
}

std::string sizes_row(const std::string& label, const std::vector<std::int64_t>& sizes,
                      std::size_t n) {
  std::vector<std::string> cells = {label};
  std::int64_t total = 0;
  for (std::size_t k = 0; k < n; ++k) {
    if (k < sizes.size()) {
      cells.push_back(std::to_string(sizes[k]));
      total += sizes[k];
    } else {
      cells.push_back("–");
    }
  }
  cells.push_back(std::to_string(total));
  return row(cells);
}

double train_samples(const json& record) {
  return static_cast<double>(record.value("n_train_samples", std::int64_t{0}));
}

// A strategy's actual training samples per session (over seeds) and their total.
std::string actual_sizes_row(const ReportData& data, const std::string& name, std::size_t n) {
  const std::vector<SeedResults>& runs = data.strategies.at(name);
  std::vector<std::string> cells = {fmt::format("{} (ours, actual)", display_name(name))};
  for (std::size_t k = 0; k < n; ++k) {
    cells.push_back(count(data, over_seeds(runs, [&](const json& doc) -> std::optional<double> {
                            const json* record = session_record(doc, k);
                            if (record == nullptr) return std::nullopt;
                            return train_samples(*record);
                          })));
  }
  const Values totals = seed_totals(runs, furthest_session(runs).value_or(0) + 1, train_samples);
  cells.push_back(count(data, totals));
  return row(cells);
}

// The memory M_k a strategy kept after each session, per source session j.
std::string memory_table(const ReportData& data, const std::string& name) {
  const std::vector<SeedResults>& runs = data.strategies.at(name);
  std::string text = fmt::format("\n{} memory M_k after each session ({}):\n\n",
                                 name == "streak" ? "STREAK" : name,
                                 data.multi_seed() ? "kept per source session"
                                                   : "kept / candidates per source "
                                                     "session");
  text += header_row(
      {"after", "|M_k|",
       data.multi_seed() ? "per session j: kept" : "per session j: kept / candidates (of |D_j|)"});
  for (std::size_t k = 0; k <= furthest_session(runs).value_or(0); ++k) {
    std::vector<const json*> memories;
    for (const SeedResults& run : runs) {
      const json* record = session_record(run.doc, k);
      if (record != nullptr && record->contains("memory"))
        memories.push_back(&record->at("memory"));
    }
    if (memories.empty()) continue;
    Values kept;
    for (const json* memory : memories) kept.push_back(memory->value("n_kept", 0.0));
    std::string parts;
    if (!data.multi_seed()) {
      for (const json& s : memories.front()->at("sessions")) {
        parts +=
            fmt::format("{}j={}: {} / {} ({})", parts.empty() ? "" : ", ", s.value("session", 0),
                        s.value("n_kept", 0), s.value("n_candidates", 0), s.value("n_source", 0));
      }
    } else {
      for (std::size_t j = 0; j <= k; ++j) {
        Values kept_j;
        for (const json* memory : memories) {
          for (const json& s : memory->at("sessions")) {
            if (s.value("session", std::size_t{0}) == j) kept_j.push_back(s.value("n_kept", 0.0));
          }
        }
        if (kept_j.empty()) continue;
        parts += fmt::format("{}j={}: {}", parts.empty() ? "" : ", ", j, ours(data, kept_j, 0));
      }
    }
    text += row({session_label(k), ours(data, kept, 0), parts});
  }
  return text;
}

std::string table5(const ReportData& data) {
  const std::size_t n = std::max<std::size_t>(n_sessions(data), 5);
  std::string text =
      "## Table V: training samples per session\n\n"
      "STREAK trains LS_k on |D_k| + |M_{k-1}|. The paper's formula (eq. 7, our default) keeps "
      "floor(|D_j| / (beta (k - j + 1))) of every session j <= k; the geometric rule keeps "
      "ceil(|D| / beta) of the newest and floor(2/3) of each older session's previous quota, "
      "which reproduces the paper's Table V exactly at |D| = 5175.\n\n";
  std::vector<std::string> columns = {"Method"};
  for (std::size_t k = 0; k < n; ++k) columns.push_back(session_label(k));
  columns.push_back("Total");
  text += header_row(columns);
  for (const std::string& name : ordered_strategies(data, {"joint", "streak", "finetuned"})) {
    text += actual_sizes_row(data, name, n);
  }
  learn::BufferConfig paper_rule;
  learn::BufferConfig geometric;
  geometric.rule = learn::BufferRule::kGeometric;
  const std::optional<std::string> buffered = buffer_strategy(data);
  if (buffered) {
    paper_rule.beta = geometric.beta =
        data.strategies.at(*buffered).front().doc.at("settings").value("beta", 10.0);
  }
  const std::vector<std::int64_t>& sizes = data.session_sizes;
  text += sizes_row("Complete, our |D_k|", learn::joint_training_sizes(sizes), n);
  text += sizes_row("STREAK paper formula, our |D_k|",
                    learn::streak_training_sizes(paper_rule, sizes), n);
  text += sizes_row("STREAK geometric rule, our |D_k|",
                    learn::streak_training_sizes(geometric, sizes), n);
  const std::vector<std::int64_t> constant(5, paper::kMeanSessionSize);
  learn::BufferConfig paper10;
  learn::BufferConfig geometric10;
  geometric10.rule = learn::BufferRule::kGeometric;
  text += sizes_row("STREAK paper formula, |D| = 5175, beta 10",
                    learn::streak_training_sizes(paper10, constant), n);
  text += sizes_row("STREAK geometric rule, |D| = 5175, beta 10",
                    learn::streak_training_sizes(geometric10, constant), n);
  text += sizes_row("Complete (paper)",
                    {paper::kTable5Complete.begin(), paper::kTable5Complete.end()}, n);
  text +=
      sizes_row("STREAK (paper)", {paper::kTable5Streak.begin(), paper::kTable5Streak.end()}, n);
  for (const std::string& name : ordered_strategies(data, {"streak"})) {
    if (has_memory(data.strategies.at(name))) text += memory_table(data, name);
  }
  return text + "\n";
}

std::string horizon_table(const ReportData& data) {
  std::string text =
      "## Moved Correct % by horizon after the last session (ours, mean over households)\n\n";
  std::vector<std::string> columns = {"Method"};
  for (int l = 0; l < scene::kMaxLookahead; ++l) {
    columns.push_back(fmt::format("{} min", scene::Horizon::kStepMin * (l + 1)));
  }
  text += header_row(columns);
  for (const std::string& name : ordered_strategies(data, {"finetuned", "joint", "streak"})) {
    const std::vector<SeedResults>& runs = data.strategies.at(name);
    const auto last = furthest_session(runs);
    if (!last) continue;
    std::vector<std::string> cells = {display_name(name)};
    for (std::size_t l = 0; l < scene::kMaxLookahead; ++l) {
      cells.push_back(ours(data, seeds_outcome(runs, *last, l).mean_percent[0]));
    }
    text += row(cells);
  }
  for (const auto& [key, label] : kBaselineNames) {
    std::vector<std::string> cells = {label};
    bool any = false;
    for (std::size_t l = 0; l < scene::kMaxLookahead; ++l) {
      std::vector<Percentages> per_household;
      for (const std::string& household : data.households) {
        if (const json* e = baseline_evaluation(data, household, key)) {
          per_household.push_back(percentages(counts_at(*e, l)));
        }
      }
      any = any || !per_household.empty();
      cells.push_back(pct(mean_percentages(per_household)[0]));
    }
    if (any) text += row(cells);
  }
  return text + "\n";
}

// OUT/results.json: every results document merged (per seed with several seeds).
json merged_results(const ReportData& data) {
  json merged{{"format", "streak-experiment-results"},
              {"version", 1},
              {"horizon_min", data.horizon_min},
              {"households", data.households},
              {"session_sizes", data.session_sizes},
              {"strategies", json::object()},
              {"baselines", data.baselines}};
  if (data.multi_seed()) merged["seeds"] = data.seeds;
  for (const auto& [name, runs] : data.strategies) {
    if (!data.multi_seed()) {
      merged["strategies"][name] = runs.front().doc;
      continue;
    }
    for (const SeedResults& run : runs) merged["strategies"][name][run.seed] = run.doc;
  }
  return merged;
}

Status write_report_files(const fs::path& dir, const ReportData& data, bool plots,
                          const std::string& title) {
  if (Status status = write_json(dir / "results.json", merged_results(data)); !status) {
    return status;
  }
  const bool figures = plots && write_plots(dir, data);
  const std::string text =
      "# " + title +
      "\n\nGenerated by `streak-experiment` from the results files in "
      "this directory (`results.json` holds every raw count, all 12 lookaheads and the change-type "
      "breakdown). Cells read \"ours (paper)\"; the paper's numbers come from the STREAK "
      "paper.\n\n" +
      evaluation_days_section(data) + seeds_section(data) + render_report(data, figures);
  return write_file_atomically(dir / "report.md", text);
}

}  // namespace

std::string render_report(const ReportData& data, bool with_figures) {
  std::string text = settings_section(data);
  text += table1(data);
  text += comparisons_section(data);
  if (data.strategies.count("finetuned")) text += table2(data);
  text += table3(data);
  text += table4(data);
  text += table5(data);
  text += horizon_table(data);
  if (with_figures) {
    text += fmt::format(
        "## Figures\n\n"
        "Figure 3 (like the paper's): Moved Correct per household after the last session{}.\n\n"
        "![Figure 3](plots/fig3_moved_correct.png)\n\n"
        "Moved Correct on each household after every session (one colour per household, one dash "
        "type per strategy{}).\n\n![Figure 3, per session](plots/fig3_per_session.png)\n\n"
        "Figure 4 (like the paper's): STREAK training samples per session, |D| + |M_{{k-1}}|, "
        "both rules forecast to 20 sessions at a constant mean |D|, with the paper's values.\n\n"
        "![Figure 4](plots/fig4_buffer.png)\n\n",
        data.multi_seed() ? " (error bars: ± sd over the seeds)" : "",
        data.multi_seed() ? "; error bars: ± sd over the seeds" : "");
  }
  return text;
}

Status write_report(const ReportOptions& options) {
  std::int32_t horizon = options.horizon_min;
  if (horizon == 0) {
    horizon = 10;
    if (auto experiment = read_json(options.out_dir / "experiment.json")) {
      horizon = experiment->value("horizon_min", 10);
    }
  }
  const auto valid = scene::Horizon::from_minutes(horizon);
  if (!valid) return valid.error();
  auto data = load_report_data(options.out_dir, *valid);
  if (!data) return data.error();
  for (const std::string& seed : data->seeds) {
    if (Status status = write_report_files(options.out_dir / seed, seed_view(*data, seed),
                                           /*plots=*/false, "STREAK experiment report: " + seed);
        !status) {
      return status;
    }
  }
  return write_report_files(
      options.out_dir, *data, options.plots,
      data->multi_seed() ? "STREAK experiment report over seeds" : "STREAK experiment report");
}

}  // namespace streak::experiment
