// SPDX-License-Identifier: Apache-2.0
// streak-experiment: `run` the continual-learning protocol, `report` the tables and plots,
// `evaluate` a saved checkpoint, `summarize` run directories of a sweep, `calibrate` the decision
// rule on a validation run. The work is in the
// streak_experiment library.
#include <iostream>
#include <map>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include "streak/cli/run_main.hpp"
#include "streak/eval/decision_rule_options.hpp"
#include "streak/experiment/experiment.hpp"
#include "streak/experiment/summary.hpp"

namespace {

using namespace streak;

// The decision rule's options (eval::DecisionRule) of `run` and `evaluate`.
void add_rule_options(CLI::App& cmd, eval::DecisionRule& rule, std::vector<double>& sweep) {
  eval::add_decision_rule_options(cmd, rule);
  cmd.add_option("--sweep-ratios", sweep,
                 "also score these move ratios on the same rollouts (results.json by_move_ratio; "
                 "for choosing --move-ratio on validation days)")
      ->delimiter(',');
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"streak-experiment: STREAK's continual-learning protocol, report and evaluation"};
  app.require_subcommand(1);
  std::string log_level = "info";
  cli::add_log_level_option(app, log_level);

  experiment::RunOptions run;
  auto* run_cmd = app.add_subcommand("run",
                                     "train the strategies session by session, evaluate, "
                                     "checkpoint, report (resumes in the same --out)");
  run_cmd->add_option("--data", run.data_dir,
                      "dataset directory (default: the embedded synthetic households, "
                      "generated into OUT/data)");
  run_cmd->add_option("--out", run.out_dir, "output directory")->capture_default_str();
  run_cmd->add_option("--strategies", run.strategies, "presets: " + learn::strategy_presets_help())
      ->delimiter(',')
      ->capture_default_str();
  run_cmd->add_option("--epochs", run.n_epochs, "epochs per session")->capture_default_str();
  learn::add_strategy_options(*run_cmd, run.overrides);  // unset: each preset's value
  run_cmd->add_option("--horizon-min", run.horizon_min, "table horizon in minutes (10..120)")
      ->capture_default_str();
  add_rule_options(*run_cmd, run.rule, run.sweep_ratios);
  run_cmd->add_option("--seed", run.seed, "model initialisation, shuffle and random-selection seed")
      ->capture_default_str();
  run_cmd->add_flag("--baselines,!--no-baselines", run.baselines, "evaluate the five baselines too")
      ->capture_default_str();
  run_cmd
      ->add_option("--households", run.households,
                   "dataset household indices in session order (default: all)")
      ->delimiter(',');
  run_cmd
      ->add_option("--synthetic-households", run.synthetic.n_households,
                   "synthetic data (no --data): households")
      ->capture_default_str();
  run_cmd
      ->add_option("--synthetic-train-days", run.synthetic.n_train_days,
                   "synthetic data: training days per household")
      ->capture_default_str();
  run_cmd
      ->add_option("--synthetic-test-days", run.synthetic.n_test_days,
                   "synthetic data: test days per household")
      ->capture_default_str();
  run_cmd
      ->add_option("--validation-days", run.validation_days,
                   "evaluate on each household's last N training days and train on the rest; the "
                   "test days are dropped on loading (0: train/test as published)")
      ->capture_default_str();
  run_cmd
      ->add_option("--seeds", run.seeds,
                   "several seeds, each a complete run into OUT/seed_<s>/; the report gives "
                   "mean ± sd over them")
      ->delimiter(',')
      ->excludes(run_cmd->get_option("--seed"));
  run_cmd
      ->add_option("--threads", run.n_threads,
                   "threads for the evaluation's rollouts (0: one per core); the results do not "
                   "depend on it")
      ->capture_default_str();
  run_cmd
      ->add_option("--start-session", run.start_session,
                   "joint only: leave out the sessions before this one (joint trains each "
                   "session from scratch, so the later ones do not change)")
      ->capture_default_str();

  experiment::ReportOptions report;
  auto* report_cmd = app.add_subcommand("report",
                                        "rebuild OUT/results.json, OUT/report.md and "
                                        "the plots from the per-strategy results");
  report_cmd->add_option("--out", report.out_dir, "output directory of a run")->required();
  report_cmd->add_option("--horizon-min", report.horizon_min, "table horizon (default: the run's)");
  report_cmd->add_flag("--plots,!--no-plots", report.plots, "draw the PNG plots with gnuplot")
      ->capture_default_str();

  experiment::EvaluateOptions evaluate;
  auto* evaluate_cmd = app.add_subcommand("evaluate",
                                          "evaluate a saved session checkpoint on a "
                                          "dataset of the same vocabulary");
  evaluate_cmd->add_option("--checkpoint", evaluate.checkpoint, "OUT/<strategy>/session_K")
      ->required();
  evaluate_cmd->add_option("--data", evaluate.data_dir, "dataset directory")->required();
  evaluate_cmd
      ->add_option("--households", evaluate.households, "dataset household indices (default: all)")
      ->delimiter(',');
  evaluate_cmd->add_option("--horizon-min", evaluate.horizon_min, "table horizon in minutes")
      ->capture_default_str();
  add_rule_options(*evaluate_cmd, evaluate.rule, evaluate.sweep_ratios);
  evaluate_cmd->add_flag("--json", evaluate.json, "print JSON instead of Markdown");
  evaluate_cmd
      ->add_option("--threads", evaluate.n_threads,
                   "threads for the rollouts (0: one per core); the results do not depend on it")
      ->capture_default_str();

  experiment::SummarizeOptions summarize;
  auto* summarize_cmd = app.add_subcommand(
      "summarize",
      "compare run directories (a sweep): per strategy and session the mean, newest and "
      "backward-transfer Moved Correct, mean ± sd over seeds, best first");
  summarize_cmd->add_option("out_dirs", summarize.out_dirs, "run directories (--out of each run)")
      ->required();
  summarize_cmd->add_option("--horizon-min", summarize.horizon_min, "horizon in minutes")
      ->capture_default_str();
  summarize_cmd->add_flag("--json", summarize.json, "print JSON instead of Markdown");

  experiment::CalibrateOptions calibrate;
  auto* calibrate_cmd = app.add_subcommand(
      "calibrate",
      "choose the move ratio per strategy from a validation run made with --sweep-ratios: the "
      "best mean Moved Correct after the last session among the ratios that keep Unmoved "
      "Correct at the bound (calibration.md, .json and plots in OUT)");
  calibrate_cmd->add_option("--out", calibrate.out_dir, "the run's --out")->required();
  calibrate_cmd->add_option("--horizon-min", calibrate.horizon_min, "horizon in minutes")
      ->capture_default_str();
  calibrate_cmd
      ->add_option("--min-unmoved-correct", calibrate.min_unmoved_correct,
                   "the lowest mean Unmoved Correct (%) a chosen ratio may have")
      ->capture_default_str();
  calibrate_cmd->add_flag("--plots,!--no-plots", calibrate.plots, "write the trade-off plots")
      ->capture_default_str();

  return cli::run_main(app, argc, argv, [&]() -> Status {
    if (auto applied = cli::apply_log_level(log_level); !applied) return applied;
    if (run_cmd->parsed()) return experiment::run_experiment(run);
    if (report_cmd->parsed()) return experiment::write_report(report);
    if (summarize_cmd->parsed()) return experiment::summarize_runs(summarize, std::cout);
    if (calibrate_cmd->parsed()) return experiment::calibrate(calibrate, std::cout);
    return experiment::evaluate_checkpoint(evaluate, std::cout);
  });
}
