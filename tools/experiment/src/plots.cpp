// SPDX-License-Identifier: Apache-2.0
// The report's figures as PNG through gnuplot (a subprocess on a generated script): Figure 3
// (Moved Correct per household after the last session, every strategy side by side, and per
// session; with several seeds as mean with ± sd error bars), Figure 4 (STREAK's training samples
// per session under both buffer rules, forecast to 20 sessions at the mean |D|, beside the
// paper's values). Without gnuplot the data and script are still written and the plots are
// skipped with a warning (render_gnuplot).
#include <array>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "io.hpp"
#include "paper.hpp"
#include "report_data.hpp"
#include "streak/core/gnuplot.hpp"
#include "streak/experiment/stats.hpp"
#include "streak/learn/buffer_quota.hpp"

namespace streak::experiment {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr std::size_t kForecastSessions = 20;

// Strategies in the figures' order, and their legend titles.
std::vector<std::string> plotted_strategies(const ReportData& data) {
  return ordered_strategies(data, {"finetuned", "streak", "joint"});
}

std::string legend_title(const std::string& strategy) {
  return strategy == "streak" ? "STREAK" : strategy;
}

// "mean sd" of Moved Correct after LS_k on household j over the seeds that have it ("NaN 0"
// when none; sd 0 for a single value, so its bar still shows).
std::string mean_sd_columns(const std::vector<SeedResults>& runs, std::size_t k, std::size_t j,
                            std::size_t lookahead) {
  const MeanSd s = mean_sd(over_seeds(runs, [&](const json& doc) -> std::optional<double> {
    const auto counts = matrix_counts(doc, k, j, lookahead);
    if (!counts) return std::nullopt;
    return counts->moved_correct_percent();
  }));
  if (s.n == 0) return "NaN 0";
  return fmt::format("{:.4f} {:.4f}", s.mean, s.n < 2 ? 0.0 : s.sd);
}

std::string fig3_data(const ReportData& data) {
  const std::vector<std::string> names = plotted_strategies(data);
  std::string text = fmt::format(
      "# household, then per strategy ({}): Moved Correct % mean and sd over seeds after its "
      "furthest session\n",
      fmt::join(names, ", "));
  for (std::size_t j = 0; j < data.households.size(); ++j) {
    text += fmt::format("D{}", j);
    for (const std::string& name : names) {
      const std::vector<SeedResults>& runs = data.strategies.at(name);
      const auto last = furthest_session(runs);
      text += ' ';
      text += last ? mean_sd_columns(runs, *last, j, data.lookahead) : "NaN 0";
    }
    text += "\n";
  }
  return text;
}

std::string fig3_sessions_data(const ReportData& data) {
  const std::size_t n = data.households.size();
  const std::vector<std::string> names = plotted_strategies(data);
  std::string text = fmt::format(
      "# session, then per strategy ({}) on D0..D{{n-1}}: Moved Correct % mean and sd\n",
      fmt::join(names, ", "));
  for (std::size_t k = 0; k < n; ++k) {
    text += std::to_string(k);
    for (const std::string& name : names) {
      for (std::size_t j = 0; j < n; ++j) {
        text += ' ';
        text += j <= k ? mean_sd_columns(data.strategies.at(name), k, j, data.lookahead)
                       : std::string("NaN 0");
      }
    }
    text += "\n";
  }
  return text;
}

std::string fig4_data(const ReportData& data) {
  double mean = static_cast<double>(paper::kMeanSessionSize);
  if (!data.session_sizes.empty()) {
    double sum = 0;
    for (const auto n : data.session_sizes) sum += static_cast<double>(n);
    mean = sum / static_cast<double>(data.session_sizes.size());
  }
  const std::vector<std::int64_t> constant(kForecastSessions, std::llround(mean));
  learn::BufferConfig formula;
  learn::BufferConfig geometric;
  geometric.rule = learn::BufferRule::kGeometric;
  std::vector<double> actual;  // mean over seeds of the buffered strategy's training samples
  if (const std::optional<std::string> name = buffer_strategy(data)) {
    const std::vector<SeedResults>& runs = data.strategies.at(*name);
    formula.beta = geometric.beta = runs.front().doc.at("settings").value("beta", 10.0);
    for (std::size_t k = 0; k <= furthest_session(runs).value_or(0); ++k) {
      const MeanSd s = mean_sd(over_seeds(runs, [&](const json& doc) -> std::optional<double> {
        const json* record = session_record(doc, k);
        if (record == nullptr) return std::nullopt;
        return record->value("n_train_samples", 0.0);
      }));
      if (s.n > 0) actual.push_back(s.mean);
    }
  }
  const auto formula_sizes = learn::streak_training_sizes(formula, constant);
  const auto geometric_sizes = learn::streak_training_sizes(geometric, constant);
  std::string text = fmt::format(
      "# session formula geometric paper ours (|D| = {} for the forecasts)\n", std::llround(mean));
  for (std::size_t k = 0; k < kForecastSessions; ++k) {
    text += fmt::format("{} {} {} {} {}\n", k, formula_sizes[k], geometric_sizes[k],
                        k < 5 ? std::to_string(paper::kTable5Streak[k]) : "NaN",
                        k < actual.size() ? fmt::format("{:.1f}", actual[k]) : "NaN");
  }
  return text;
}

// With several seeds every Moved Correct value carries an error bar of ± sd over the seeds.
std::string gnuplot_script(const ReportData& data) {
  const std::size_t n = data.households.size();
  const std::vector<std::string> names = plotted_strategies(data);
  const bool error_bars = data.multi_seed();
  std::string s =
      "# Generated by streak-experiment report. Run: gnuplot plots.gp\n"
      "set terminal pngcairo size 960,560 font 'sans,11'\n"
      "set datafile missing 'NaN'\n"
      "set grid ytics\n"
      "set key outside right top\n";
  s += fmt::format(
      "set output 'fig3_moved_correct.png'\n"
      "set title 'Moved Correct per household after the last session (horizon {} min)'\n"
      "set ylabel 'Moved Correct (%)'\nset yrange [0:*]\n"
      "set style data histograms\nset style histogram {} gap 1\n"
      "set style fill solid 0.85 border -1\nset boxwidth 0.9\nplot ",
      data.horizon_min, error_bars ? "errorbars lw 1" : "clustered");
  for (std::size_t i = 0; i < names.size(); ++i) {
    const std::size_t mean_column = 2 + 2 * i;
    s +=
        fmt::format("{} using {}{}{} title '{}'{}", i == 0 ? "'fig3.dat'" : "''", mean_column,
                    error_bars ? fmt::format(":{}", mean_column + 1) : "", i == 0 ? ":xtic(1)" : "",
                    legend_title(names[i]), i + 1 < names.size() ? ", " : "\n");
  }
  if (names.empty()) s += "NaN notitle\n";
  s += "set output 'fig3_per_session.png'\n"
       "set title 'Moved Correct on each household after every session'\n"
       "set style data linespoints\nset xlabel 'learning session'\nset xtics 1\n"
       "unset boxwidth\nset style fill empty\n";
  // Half a session of margin, so the first and last error bars are not on the frame.
  s += fmt::format("set xrange [-0.5:{}.5]\nplot ", n > 0 ? n - 1 : 0);
  std::vector<std::string> lines;
  for (std::size_t i = 0; i < names.size(); ++i) {
    for (std::size_t j = 0; j < n; ++j) {
      const std::size_t mean_column = 2 + 2 * (i * n + j);
      lines.push_back(fmt::format("{} using 1:{}{} with {} lt {} dt {} title '{} D{}'",
                                  lines.empty() ? "'fig3_sessions.dat'" : "''", mean_column,
                                  error_bars ? fmt::format(":{}", mean_column + 1) : "",
                                  error_bars ? "yerrorlines" : "linespoints", j + 1, i + 1,
                                  legend_title(names[i]), j));
    }
  }
  s += lines.empty() ? std::string("NaN notitle") : fmt::format("{}", fmt::join(lines, ", "));
  s += "\n";
  s += "set output 'fig4_buffer.png'\nset xrange [*:*]\n"
       "set title 'STREAK training samples per session (|D| + |M_{k-1}|)'\n"
       "set ylabel 'samples'\nset yrange [0:*]\nset xlabel 'learning session'\nset xtics 2\n"
       "plot 'fig4.dat' using 1:2 with lines lw 2 title 'paper formula (forecast)', "
       "'' using 1:3 with lines lw 2 title 'geometric rule (forecast)', "
       "'' using 1:4 with points pt 7 ps 1.5 title 'paper Table V', "
       "'' using 1:5 with points pt 5 ps 1.2 title 'ours'\n";
  return s;
}

}  // namespace

bool write_plots(const fs::path& out_dir, const ReportData& data) {
  const std::array<NamedText, 4> files = {{
      {"fig3.dat", fig3_data(data)},
      {"fig3_sessions.dat", fig3_sessions_data(data)},
      {"fig4.dat", fig4_data(data)},
      {"plots.gp", gnuplot_script(data)},
  }};
  return render_gnuplot(out_dir / "plots", files, "plots.gp");
}

}  // namespace streak::experiment
