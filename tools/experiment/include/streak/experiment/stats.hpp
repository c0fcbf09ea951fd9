// SPDX-License-Identifier: Apache-2.0
// Mean ± sd over seeds. The sd is the sample standard deviation (n - 1 in the denominator): the
// seeds run are a sample of the seeds one could have run, and the sd estimates their spread. And
// the paired t-test of two strategies run with the same seeds.
#pragma once

#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include <fmt/format.h>

namespace streak::experiment {

struct MeanSd {
  double mean = std::numeric_limits<double>::quiet_NaN();
  double sd = std::numeric_limits<double>::quiet_NaN();  // NaN for fewer than 2 values
  std::size_t n = 0;
};

inline MeanSd mean_sd(const std::vector<double>& values) {
  MeanSd s;
  s.n = values.size();
  if (s.n == 0) return s;
  double sum = 0.0;
  for (const double v : values) sum += v;
  s.mean = sum / static_cast<double>(s.n);
  if (s.n < 2) return s;
  double squares = 0.0;
  for (const double v : values) squares += (v - s.mean) * (v - s.mean);
  s.sd = std::sqrt(squares / static_cast<double>(s.n - 1));
  return s;
}

// "mean ± sd" ("mean" alone for one value) with `decimals` decimals, "[n=k]" appended when the
// k values are fewer than n_expected (seeds that have not got that far); "–" for none.
inline std::string format_mean_sd(const std::vector<double>& values, std::size_t n_expected,
                                  int decimals = 2) {
  if (values.empty()) return "–";
  const MeanSd s = mean_sd(values);
  std::string text = s.n < 2 ? fmt::format("{:.{}f}", s.mean, decimals)
                             : fmt::format("{:.{}f} ± {:.{}f}", s.mean, decimals, s.sd, decimals);
  if (s.n < n_expected) text += fmt::format(" [n={}]", s.n);
  return text;
}

// The paired t-test of differences a_i - b_i (one per seed both strategies ran: a seed fixes the
// model initialisation and every order, so the runs of one seed are paired): their count, mean
// and sd, t = mean / (sd / sqrt(n)), and the two-sided p of Student's t with n - 1 degrees of
// freedom. t and p are NaN for fewer than 2 differences or differences without spread.
struct PairedTest {
  std::size_t n = 0;
  double mean_difference = std::numeric_limits<double>::quiet_NaN();
  double sd_difference = std::numeric_limits<double>::quiet_NaN();
  double t = std::numeric_limits<double>::quiet_NaN();
  double p = std::numeric_limits<double>::quiet_NaN();
};
PairedTest paired_t_test(const std::vector<double>& differences);

}  // namespace streak::experiment
