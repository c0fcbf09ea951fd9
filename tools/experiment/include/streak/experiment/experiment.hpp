// SPDX-License-Identifier: Apache-2.0
// streak-experiment's three commands as library functions (the executable is a thin CLI shell;
// tests call these directly):
//   run_experiment     the protocol of algorithm.md sections 4-5: sessions D_0 -> D_k in
//                      household order; after each session a checkpoint, the evaluation on the
//                      test days of every household seen so far, and the results written;
//                      resumes after the last completed session of each strategy.
//   write_report       OUT/results.json, OUT/report.md (Tables I-V beside the paper's) and the
//                      PNG plots, merged from the per-strategy and baseline results files.
//   evaluate_checkpoint  a saved session checkpoint on any dataset of the same vocabulary.
//
// Output layout: OUT/data (synthetic households when no --data), OUT/baselines/results.json,
// OUT/<strategy>/{settings.json, results.json, session_K.ckpt, session_K.json},
// OUT/results.json, OUT/report.md, OUT/plots/*.png. Each strategy is self-contained, so
// strategies may run in separate processes into the same OUT. With --seeds the strategies go to
// OUT/seed_<s>/<strategy>/ (and OUT/seed_<s>/report.md), and OUT/report.md gives mean ± sd over
// the seeds.
#pragma once

#include <cstdint>
#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

#include "streak/core/result.hpp"
#include "streak/eval/first_move.hpp"
#include "streak/learn/buffer_quota.hpp"
#include "streak/learn/seed.hpp"
#include "streak/learn/strategy_options.hpp"
#include "streak/scene/synthetic.hpp"

namespace streak::experiment {

struct RunOptions {
  std::filesystem::path data_dir;  // empty: the embedded synthetic households, in OUT/data
  std::filesystem::path out_dir = "experiment-out";
  // Strategy presets (learn::strategy_preset); each runs into OUT/<name>.
  std::vector<std::string> strategies = {"finetuned", "joint", "streak", "streak-paper"};
  std::int32_t n_epochs = learn::kDefaultEpochs;
  learn::StrategyOverrides overrides;  // applied to every preset it concerns
  std::int32_t horizon_min = 10;       // tables only: a scene::Horizon
  eval::DecisionRule rule;             // the evaluation's (the paper's argmax rule by default)
  // Also evaluated on every rollout, for choosing the rule on validation days: each ratio's
  // counts go into results.json (by_move_ratio) and `streak-experiment calibrate` reads them.
  std::vector<double> sweep_ratios;
  std::uint64_t seed = learn::kDefaultSeed;
  bool baselines = true;
  std::vector<std::int32_t> households;  // dataset household indices in session order; empty = all
  scene::SyntheticConfig synthetic;      // used when data_dir is empty
  bool report = true;                    // rebuild OUT/report.md after every session
  // Evaluate on each household's last N training days and train on the rest; the test days are
  // dropped on loading (validation_split.hpp). 0: the protocol's train/test split.
  std::int32_t validation_days = 0;
  // Several seeds: each a complete single-seed experiment in OUT/seed_<s>/ (then `seed` is
  // unused); empty: the single seed `seed` in OUT.
  std::vector<std::uint64_t> seeds;
  // Threads for the evaluation's rollouts (test days split among them, one model copy each);
  // the results do not depend on it. 0: one per core.
  std::int32_t n_threads = 0;
  // Joint only: sessions before this one are left out (recorded as skipped, no evaluation).
  // Joint trains LS_k from scratch on D_0..D_k, so its later sessions are the same either way;
  // e.g. the last session alone is the joint upper bound after all households, at a fraction
  // of the cost.
  std::int32_t start_session = 0;
};

// kConfig for an out-of-range option.
Status validate_run_options(const RunOptions& options);
// Errors: kConfig (options, a settings mismatch with an earlier run into the same OUT), kIo,
// the dataset loader's and the checkpoint's errors.
Status run_experiment(const RunOptions& options);

struct ReportOptions {
  std::filesystem::path out_dir;
  std::int32_t horizon_min = 0;  // 0: the last run's --horizon-min (OUT/experiment.json), else 10
  bool plots = true;
};

// Rebuilds OUT/results.json, OUT/report.md and OUT/plots from what OUT holds (with seed_<s>
// directories: over the seeds, plus each seed's results.json and report.md in its directory).
// kIo if nothing is there to report.
Status write_report(const ReportOptions& options);

struct EvaluateOptions {
  std::filesystem::path checkpoint;  // OUT/<strategy>/session_K (with or without .json/.ckpt)
  std::filesystem::path data_dir;
  std::vector<std::int32_t> households;  // dataset indices; empty = all
  std::int32_t horizon_min = 10;
  eval::DecisionRule rule;
  std::vector<double> sweep_ratios;  // also scored (JSON only)
  bool json = false;                 // JSON instead of Markdown
  // Threads for the rollouts (test days split among them, one model copy each); the results do
  // not depend on it. 0: one per core.
  std::int32_t n_threads = 0;
};

// Prints the evaluation tables (or JSON) of the checkpoint on the dataset's test days.
Status evaluate_checkpoint(const EvaluateOptions& options, std::ostream& out);

struct CalibrateOptions {
  std::filesystem::path out_dir;  // an experiment's OUT, run with --sweep-ratios
  std::int32_t horizon_min = 10;
  double min_unmoved_correct = 99.0;  // percent
  bool plots = true;
};

// Chooses the decision rule's move ratio per strategy of OUT by the rule written down before any
// run (docs/results.md): the highest mean Moved Correct at the horizon after the furthest
// session (mean over the households seen, then over the seeds) among the swept ratios whose mean
// Unmoved Correct is at least min_unmoved_correct; on a tie the ratio nearest 1 (the paper's
// rule). Writes OUT/calibration.md (the choice and every swept ratio, mean ± sd over seeds),
// OUT/calibration.json and OUT/plots/calibration_<strategy>.png (Moved Correct against Unmoved
// Correct as the ratio sweeps, the chosen point and the paper's marked), and prints the report.
// kIo if OUT holds no result with swept ratios.
Status calibrate(const CalibrateOptions& options, std::ostream& out);

}  // namespace streak::experiment
