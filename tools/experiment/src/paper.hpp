// SPDX-License-Identifier: Apache-2.0
// The STREAK paper's published numbers (algorithm.md section 5), printed beside ours. All
// percentages are "Moved Correct" unless noted; Table I is the mean over households 0..4 after
// LS_4; Table IV is minutes on an RTX 3080 GPU.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string_view>

namespace streak::experiment::paper {

// Moved Correct, Moved Wrong, Moved Missed, Unmoved Correct, Unmoved Wrong.
inline constexpr std::array<double, 5> kTable1Finetuned = {17.46, 4.25, 78.28, 98.51, 1.49};
inline constexpr std::array<double, 5> kTable1Complete = {28.15, 3.36, 68.49, 99.74, 0.26};
inline constexpr std::array<double, 5> kTable1Streak = {25.20, 4.43, 70.08, 98.58, 1.42};

// Table II: finetuned after LS_k (row) on household j <= k (column).
inline constexpr std::array<std::array<double, 5>, 5> kTable2Finetuned = {{
    {44.35, 0, 0, 0, 0},
    {8.69, 36.98, 0, 0, 0},
    {21.8, 6.74, 44.33, 0, 0},
    {20.24, 9.38, 13.75, 34.11, 0},
    {12.39, 13.12, 23.5, 2.43, 35.88},
}};

// Table III: the newest household after each session.
inline constexpr std::array<double, 5> kTable3Complete = {34.91, 25.44, 21.89, 26.08, 32.45};
inline constexpr std::array<double, 5> kTable3Streak = {35.71, 27.73, 23.42, 20.72, 39.03};

// Table IV: training minutes per session (GPU).
inline constexpr std::array<double, 5> kTable4Complete = {22.5, 42.5, 65.8, 70.0, 108.0};
inline constexpr double kTable4CompleteTotal = 308.8;
inline constexpr std::array<double, 5> kTable4Streak = {21.6, 33.3, 35.8, 35.8, 40.0};
inline constexpr double kTable4StreakTotal = 166.5;

// Table V: training samples per session (as printed: 15420 is not 3 x 5175 = 15525).
inline constexpr std::array<std::int64_t, 5> kTable5Complete = {5175, 10350, 15420, 20700, 25875};
inline constexpr std::int64_t kTable5CompleteTotal = 77520;
inline constexpr std::array<std::int64_t, 5> kTable5Streak = {5175, 5693, 6038, 6268, 6421};
inline constexpr std::int64_t kTable5StreakTotal = 29595;
inline constexpr std::int64_t kMeanSessionSize = 5175;  // the paper's mean |D|

// The paper's method a strategy's row stands for. STREAK's numbers go on both our `streak` (our
// defaults) and `streak-paper` (the paper's settings) rows: both are the paper's method. Other
// strategies have no paper numbers.
enum class Method { kFinetuned, kComplete, kStreak };

inline std::optional<Method> method_of(std::string_view strategy) {
  if (strategy == "finetuned") return Method::kFinetuned;
  if (strategy == "joint") return Method::kComplete;
  if (strategy == "streak" || strategy == "streak-paper") return Method::kStreak;
  return std::nullopt;
}

inline std::optional<std::array<double, 5>> table1(std::string_view strategy) {
  const std::optional<Method> method = method_of(strategy);
  if (!method) return std::nullopt;
  switch (*method) {
    case Method::kFinetuned: return kTable1Finetuned;
    case Method::kComplete: return kTable1Complete;
    case Method::kStreak: return kTable1Streak;
  }
  return std::nullopt;
}

// Table III's row (finetuned: Table II's diagonal).
inline std::optional<std::array<double, 5>> table3(std::string_view strategy) {
  const std::optional<Method> method = method_of(strategy);
  if (!method) return std::nullopt;
  switch (*method) {
    case Method::kFinetuned: return std::array<double, 5>{44.35, 36.98, 44.33, 34.11, 35.88};
    case Method::kComplete: return kTable3Complete;
    case Method::kStreak: return kTable3Streak;
  }
  return std::nullopt;
}

}  // namespace streak::experiment::paper
