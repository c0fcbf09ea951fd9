// SPDX-License-Identifier: Apache-2.0
// `streak-experiment run`: the continual-learning protocol (algorithm.md sections 4-5). For each
// strategy: resume after the last completed session found in OUT/<strategy>, then for every
// remaining session k train (StrategyRunner), checkpoint, evaluate on the test days of the
// households of sessions 0..k, and rewrite OUT/<strategy>/results.json; the merged report is
// rebuilt after every session. The baselines are fitted on each household's own training days
// and evaluated once per household (OUT/baselines/results.json).
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <system_error>

#include <fmt/ranges.h>
#include <spdlog/spdlog.h>

#include "io.hpp"
#include "report_data.hpp"
#include "seeds.hpp"
#include "settings.hpp"
#include "streak/eval/baselines.hpp"
#include "streak/eval/evaluation.hpp"
#include "streak/eval/first_move.hpp"
#include "streak/eval/json.hpp"
#include "streak/eval/parallel_evaluation.hpp"
#include "streak/experiment/experiment.hpp"
#include "streak/experiment/validation_split.hpp"
#include "streak/learn/gtm_predictor.hpp"
#include "streak/learn/model_mask.hpp"
#include "streak/learn/strategy.hpp"
#include "streak/model/kernel_isa.hpp"
#include "streak/scene/dataset.hpp"

namespace streak::experiment {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// The embedded synthetic households in OUT/data, generated once (atomically: parallel runs into
// the same OUT may race here).
Result<fs::path> ensure_synthetic_data(const fs::path& out_dir,
                                       const scene::SyntheticConfig& config) {
  const fs::path data = out_dir / "data";
  if (fs::exists(data / "union_nodes.csv")) return data;
  const fs::path tmp = out_dir / fmt::format("data.tmp.{}", static_cast<long>(::getpid()));
  std::error_code ec;
  fs::remove_all(tmp, ec);
  if (Status status = scene::write_synthetic_dataset(tmp, config); !status) return status.error();
  fs::rename(tmp, data, ec);
  if (ec) {
    fs::remove_all(tmp, ec);
    if (!fs::exists(data / "union_nodes.csv")) {
      return make_error(ErrorCode::kIo, "{}: cannot create the synthetic dataset", data.string());
    }
  }
  spdlog::info("synthetic households ({} households, {} train / {} test days, seed {}) in {}",
               config.n_households, config.n_train_days, config.n_test_days, config.seed,
               data.string());
  return data;
}

std::int64_t count_samples(const std::vector<scene::Day>& days) {
  std::int64_t n = 0;
  for (const scene::Day& day : days) n += static_cast<std::int64_t>(day.samples.size());
  return n;
}

json evaluation_json(const eval::EvaluationResult& result, const std::string& household_name) {
  json j = result;
  j["household_name"] = household_name;
  return j;
}

// Everything one process needs about the run's data.
struct RunData {
  explicit RunData(scene::Dataset loaded)
      : dataset(std::move(loaded)),
        eval_mask(dataset.vocabulary.dynamic_mask()),
        model_mask(learn::model_mask(dataset.vocabulary)) {}

  scene::Dataset dataset;
  Eigen::MatrixXf eval_mask;  // N x N
  model::DynamicMask model_mask;
  std::vector<std::int32_t> session_households;             // dataset indices, session order
  std::vector<std::vector<learn::SessionSample>> sessions;  // D_k

  const scene::Household& household(std::int32_t session) const {
    return dataset.households[static_cast<std::size_t>(
        session_households[static_cast<std::size_t>(session)])];
  }
};

Status run_baselines(const RunOptions& options, const RunData& data) {
  const fs::path dir = options.out_dir / "baselines";
  fs::create_directories(dir);
  const fs::path path = dir / "results.json";
  json settings = baseline_settings(options, data.dataset);
  record_validation_split(settings, options.validation_days);
  json doc{{"format", kBaselineResultsFormat},
           {"version", 1},
           {"settings", settings},
           {"households", json::object()}};
  if (fs::exists(path)) {
    auto stored = read_json(path);
    if (!stored) return stored.error();
    if (stored->value("settings", json()) != settings) {
      return make_error(ErrorCode::kConfig,
                        "{}: the baselines were computed with other settings ({} vs now {}); "
                        "use another --out or delete that directory",
                        path.string(), stored->value("settings", json()).dump(), settings.dump());
    }
    doc = std::move(*stored);
  }
  eval::EvaluationOptions eval_options;
  eval_options.rule = options.rule;
  for (std::size_t k = 0; k < data.session_households.size(); ++k) {
    const scene::Household& household = data.household(static_cast<std::int32_t>(k));
    const std::string fingerprint = household_fingerprint(household);
    json& entry = doc["households"][household.name];
    if (entry.is_object() && entry.value("fingerprint", "") == fingerprint) continue;
    const auto start = std::chrono::steady_clock::now();
    json evaluations = json::array();
    const auto household_index = data.session_households[k];
    for (auto& baseline : eval::make_baselines(household.train, data.eval_mask)) {
      const eval::EvaluationResult result = eval::evaluate_household(
          *baseline, household, household_index, data.eval_mask, eval_options);
      evaluations.push_back(evaluation_json(result, household.name));
    }
    entry = json{{"fingerprint", fingerprint}, {"evaluations", evaluations}};
    spdlog::info("baselines on {}: {} s", household.name,
                 std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    if (Status status = write_json(path, doc); !status) return status;
  }
  return ok_status();
}

// Planned training samples per session (for the run ETA).
std::vector<std::int64_t> planned_sizes(const learn::StrategyConfig& config, const RunData& data) {
  std::vector<std::int64_t> sizes;
  for (const auto& session : data.sessions)
    sizes.push_back(static_cast<std::int64_t>(session.size()));
  switch (config.strategy) {
    case learn::Strategy::kFinetuned: return sizes;
    case learn::Strategy::kJoint: return learn::joint_training_sizes(sizes);
    case learn::Strategy::kStreak: return learn::streak_training_sizes(config.buffer, sizes);
  }
  return sizes;
}

class StrategyRun {
 public:
  // Writes seed_dir/<preset>: OUT/<preset>, or OUT/seed_<s>/<preset> with --seeds; options carry
  // the seed, config = strategy_config(options, preset).
  StrategyRun(const RunOptions& options, const RunData& data, const std::string& preset,
              learn::StrategyConfig config, const fs::path& seed_dir)
      : options_(options),
        data_(data),
        strategy_(config.strategy),
        name_(preset),
        dir_(seed_dir / name_),
        config_(config),
        n_threads_(evaluation_threads(options.n_threads)) {}

  Status run() {
    spdlog::info("{}: seed {} in {} (GTM kernels {})", name_, options_.seed, dir_.string(),
                 model::kernel_isa());
    fs::create_directories(dir_);
    if (Status status = load_previous(); !status) return status;
    learn::InMemoryStore store;
    learn::StrategyRunner runner(data_.model_mask, config_, store);
    if (resume_session_ >= 0) {
      if (Status status = restore(runner); !status) return status;
    }
    const auto n_sessions = static_cast<std::int32_t>(data_.sessions.size());
    if (runner.n_completed_sessions() >= n_sessions) {
      spdlog::info("{}: all {} sessions already completed in {}", name_, n_sessions, dir_.string());
    }
    while (runner.n_completed_sessions() < options_.start_session) skip_session(runner);
    planned_ = planned_sizes(config_, data_);
    if (strategy_ == learn::Strategy::kStreak) log_buffer_rules();
    while (runner.n_completed_sessions() < n_sessions) {
      if (Status status = run_session(runner); !status) return status;
    }
    return ok_status();
  }

 private:
  fs::path session_base(std::int32_t k) const { return dir_ / fmt::format("session_{}", k); }

  // Settings check and the resume point: the last session with both a results record and a
  // checkpoint (later records are dropped and their sessions rerun).
  Status load_previous() {
    json wanted =
        strategy_settings(name_, config_, options_, data_.dataset, data_.session_households);
    record_validation_split(wanted, options_.validation_days);
    results_ = json{{"format", kStrategyResultsFormat},
                    {"version", 1},
                    {"strategy", name_},
                    {"settings", wanted},
                    {"households", json::array()},
                    {"session_sizes", json::array()},
                    {"sessions", json::array()}};
    for (std::size_t k = 0; k < data_.sessions.size(); ++k) {
      results_["households"].push_back(data_.household(static_cast<std::int32_t>(k)).name);
      results_["session_sizes"].push_back(data_.sessions[k].size());
    }
    const fs::path results_path = dir_ / "results.json";
    if (fs::exists(results_path)) {
      auto stored = read_json(results_path);
      if (!stored) return stored.error();
      results_["sessions"] = stored->value("sessions", json::array());
    }
    std::int32_t n_records = 0;
    for (const json& record : results_["sessions"]) {
      if (record.value("session", -1) != n_records) break;
      ++n_records;
    }
    resume_session_ = -1;
    for (std::int32_t k = n_records - 1; k >= 0; --k) {
      if (fs::exists(learn::checkpoint_json_path(session_base(k)))) {
        resume_session_ = k;
        break;
      }
    }
    const fs::path settings_path = dir_ / "settings.json";
    if (fs::exists(settings_path) && resume_session_ >= 0) {
      auto stored = read_json(settings_path);
      if (!stored) return stored.error();
      const std::string differences = settings_mismatch(*stored, wanted, resume_session_ + 1);
      if (!differences.empty()) {
        return make_error(ErrorCode::kConfig,
                          "{}: {} sessions were completed with other settings; refusing to mix "
                          "them (use another --out, or delete {}):{}",
                          settings_path.string(), resume_session_ + 1, dir_.string(), differences);
      }
    }
    json sessions = json::array();
    for (std::int32_t k = 0; k <= resume_session_; ++k) sessions.push_back(results_["sessions"][k]);
    results_["sessions"] = sessions;
    return write_json(settings_path, wanted);
  }

  Status restore(learn::StrategyRunner& runner) {
    auto checkpoint = learn::load_strategy_checkpoint(session_base(resume_session_));
    if (!checkpoint) return checkpoint.error();
    const auto lookup = [this](const learn::SampleKey& key) -> const scene::Sample* {
      if (key.session < 0 || key.session >= static_cast<std::int32_t>(data_.sessions.size())) {
        return nullptr;
      }
      return learn::find_sample(data_.household(key.session), key);
    };
    if (Status status = runner.restore(*checkpoint, lookup); !status) return status;
    spdlog::info("{}: resuming after session {} ({})", name_, resume_session_,
                 session_base(resume_session_).string());
    return ok_status();
  }

  // Both buffer rules' training sizes for these sessions (the formula is the default; the
  // geometric rule is what the paper's Table V fits).
  void log_buffer_rules() const {
    std::vector<std::int64_t> sizes;
    for (const auto& session : data_.sessions) {
      sizes.push_back(static_cast<std::int64_t>(session.size()));
    }
    for (const learn::BufferRule rule :
         {learn::BufferRule::kPaper, learn::BufferRule::kGeometric}) {
      learn::BufferConfig buffer = config_.buffer;
      buffer.rule = rule;
      spdlog::info("streak: training samples per session with the {} rule{}: {}",
                   learn::buffer_rule_name(rule), rule == config_.buffer.rule ? " (used)" : "",
                   fmt::join(learn::streak_training_sizes(buffer, sizes), ", "));
    }
  }

  void log_progress(std::int32_t k, const learn::EpochProgress& p) const {
    // Training ETA: the rest of this session plus the later sessions at the current throughput.
    double remaining =
        static_cast<double>(p.n_epochs - p.epoch - 1) * static_cast<double>(p.n_samples);
    for (std::size_t j = static_cast<std::size_t>(k) + 1; j < planned_.size(); ++j) {
      remaining += static_cast<double>(planned_[j]) * config_.n_epochs;
    }
    const double run_eta = p.samples_per_s > 0 ? remaining / p.samples_per_s : 0.0;
    const double move_ratio = p.n_true_moves > 0 ? static_cast<double>(p.n_predicted_moves) /
                                                       static_cast<double>(p.n_true_moves)
                                                 : 0.0;
    spdlog::info(
        "{} LS{} ({}) epoch {}/{} loss {:.5f}{} | moves predicted/true {:.3f} | {:.0f} "
        "samples/s | session ETA {} | run ETA {}",
        name_, k, data_.household(k).name, p.epoch + 1, p.n_epochs, p.mean_loss,
        strategy_ == learn::Strategy::kStreak
            ? fmt::format(" penalty {:.3g} (x{:.3g} of the loss)", p.penalty,
                          p.mean_loss > 0 ? p.penalty / p.mean_loss : 0.0)
            : std::string(),
        move_ratio, p.samples_per_s, format_duration(p.eta_s), format_duration(run_eta));
  }

  // A joint session before --start-session: no training, no evaluation, a record that says so.
  void skip_session(learn::StrategyRunner& runner) {
    const std::int32_t k = runner.n_completed_sessions();
    runner.skip_session();
    spdlog::info("{} LS{}: skipped (--start-session {})", name_, k, options_.start_session);
    results_["sessions"].push_back(json{{"session", k},
                                        {"household", data_.household(k).name},
                                        {"skipped", true},
                                        {"evaluations", json::array()}});
  }

  Status run_session(learn::StrategyRunner& runner) {
    const std::int32_t k = runner.n_completed_sessions();
    const scene::Household& household = data_.household(k);
    spdlog::info("{} LS{}: training on {} ({} new samples, {} epochs)", name_, k, household.name,
                 data_.sessions[static_cast<std::size_t>(k)].size(), config_.n_epochs);
    auto outcome = runner.run_session(data_.sessions,
                                      [&](const learn::EpochProgress& p) { log_progress(k, p); });
    if (!outcome) return outcome.error();

    auto checkpoint = runner.checkpoint();
    if (!checkpoint) return checkpoint.error();
    checkpoint->metadata = json{{"household", household.name}, {"settings", results_["settings"]}};
    if (Status status = learn::save_strategy_checkpoint(session_base(k), *checkpoint); !status) {
      return status;
    }

    const auto eval_start = std::chrono::steady_clock::now();
    eval::EvaluationOptions eval_options;
    eval_options.rule = options_.rule;
    eval_options.sweep_ratios = options_.sweep_ratios;
    const eval::PredictorFactory copy_of_model = [&] {
      return learn::gtm_predictor_copy(runner.model(), name_);
    };
    json evaluations = json::array();
    for (std::int32_t j = 0; j <= k; ++j) {
      const scene::Household& seen = data_.household(j);
      const eval::EvaluationResult result = eval::evaluate_household_in_parallel(
          copy_of_model, seen, j, data_.eval_mask, eval_options, n_threads_);
      const std::size_t l = scene::Horizon::from_minutes(options_.horizon_min)->index();
      spdlog::info("{} LS{} on {}: moved correct {:.2f}% ({} of {}) at {} min", name_, k, seen.name,
                   result.by_lookahead[l].moved_correct_percent(),
                   result.by_lookahead[l].n_moved_correct, result.by_lookahead[l].n_moved(),
                   options_.horizon_min);
      evaluations.push_back(evaluation_json(result, seen.name));
    }
    const double eval_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - eval_start).count();

    json record{{"session", k},
                {"household", household.name},
                {"household_index", data_.session_households[static_cast<std::size_t>(k)]},
                {"n_epochs", config_.n_epochs},
                {"n_new_samples", outcome->n_new_samples},
                {"n_replay_samples", outcome->n_replay_samples},
                {"n_train_samples", outcome->n_train_samples},
                {"train_seconds", outcome->training.seconds},
                {"fisher_seconds", outcome->fisher_seconds},
                {"eval_seconds", eval_seconds},
                {"n_steps", outcome->training.n_steps},
                {"epoch_loss", outcome->training.epoch_loss},
                {"epoch_penalty", outcome->training.epoch_penalty},
                {"epoch_move_ratio", outcome->training.epoch_move_ratio},
                {"final_penalty", outcome->training.final_penalty},
                {"evaluations", evaluations}};
    if (outcome->curation) {
      json per_session = json::array();
      for (const learn::CurationSessionReport& s : outcome->curation->sessions) {
        per_session.push_back({{"session", s.session},
                               {"n_source", s.n_source},
                               {"n_candidates", s.n_candidates},
                               {"n_kept", s.n_kept}});
      }
      record["curation_seconds"] = outcome->curation->seconds;
      record["memory"] = json{{"n_kept", outcome->curation->n_kept}, {"sessions", per_session}};
    }
    results_["sessions"].push_back(record);
    if (Status status = write_json(dir_ / "results.json", results_); !status) return status;
    spdlog::info("{} LS{} done: train {}, Fisher {}, curation {}, evaluation {}", name_, k,
                 format_duration(outcome->training.seconds),
                 format_duration(outcome->fisher_seconds),
                 format_duration(outcome->curation ? outcome->curation->seconds : 0.0),
                 format_duration(eval_seconds));
    if (options_.report) {
      ReportOptions report;
      report.out_dir = options_.out_dir;
      report.horizon_min = options_.horizon_min;
      if (Status status = write_report(report); !status) {
        spdlog::warn("report not rebuilt: {}", status.error().message);
      }
    }
    return ok_status();
  }

  const RunOptions& options_;
  const RunData& data_;
  learn::Strategy strategy_;
  std::string name_;
  fs::path dir_;
  learn::StrategyConfig config_;
  json results_;
  std::int32_t resume_session_ = -1;
  std::vector<std::int64_t> planned_;
  std::int32_t n_threads_;  // evaluation threads
};

}  // namespace

Status validate_run_options(const RunOptions& options) {
  if (options.strategies.empty()) return make_error(ErrorCode::kConfig, "no strategy to run");
  if (auto horizon = scene::Horizon::from_minutes(options.horizon_min); !horizon) {
    return horizon.error();
  }
  if (Status status = validate_rule_options(options.rule, options.sweep_ratios); !status) {
    return status;
  }
  if (options.out_dir.empty()) return make_error(ErrorCode::kConfig, "--out must not be empty");
  if (options.validation_days < 0) {
    return make_error(ErrorCode::kConfig, "--validation-days must be >= 0, got {}",
                      options.validation_days);
  }
  if (Status status = validate_seeds(options.seeds); !status) return status;
  if (Status status = validate_threads(options.n_threads); !status) return status;
  if (options.start_session < 0) {
    return make_error(ErrorCode::kConfig, "--start-session must be >= 0, got {}",
                      options.start_session);
  }
  for (const std::string& preset : options.strategies) {
    auto config = strategy_config(options, preset);
    if (!config) return config.error();
    if (options.start_session > 0 && config->strategy != learn::Strategy::kJoint) {
      return make_error(ErrorCode::kConfig,
                        "--start-session {}: only joint can leave sessions out ('{}' carries "
                        "its model from one session to the next)",
                        options.start_session, preset);
    }
    if (Status status = learn::validate_strategy_config(*config); !status) return status;
  }
  return scene::validate_synthetic_config(options.synthetic);
}

Status run_experiment(const RunOptions& options) {
  if (Status status = validate_run_options(options); !status) return status;
  std::error_code ec;
  fs::create_directories(options.out_dir, ec);
  if (ec) {
    return make_error(ErrorCode::kIo, "{}: cannot create: {}", options.out_dir.string(),
                      ec.message());
  }
  fs::path data_dir = options.data_dir;
  if (data_dir.empty()) {
    auto synthetic = ensure_synthetic_data(options.out_dir, options.synthetic);
    if (!synthetic) return synthetic.error();
    data_dir = *synthetic;
  }
  const auto load_start = std::chrono::steady_clock::now();
  auto dataset = scene::load_dataset(data_dir);
  if (!dataset) return dataset.error();
  if (Status status = apply_validation_split(*dataset, options.validation_days); !status) {
    return make_error(ErrorCode::kConfig, "{}: {}", data_dir.string(), status.error().message);
  }

  RunData data(std::move(*dataset));
  const auto n_households = static_cast<std::int32_t>(data.dataset.households.size());
  if (options.households.empty()) {
    for (std::int32_t h = 0; h < n_households; ++h) data.session_households.push_back(h);
  } else {
    for (const std::int32_t h : options.households) {
      if (h < 0 || h >= n_households) {
        return make_error(ErrorCode::kConfig, "--households: {} is not in 0..{} ({})", h,
                          n_households - 1, data_dir.string());
      }
      data.session_households.push_back(h);
    }
  }
  if (data.session_households.empty()) {
    return make_error(ErrorCode::kConfig, "{}: no household to train on", data_dir.string());
  }
  if (options.start_session >= static_cast<std::int32_t>(data.session_households.size())) {
    return make_error(ErrorCode::kConfig, "--start-session {}: there are only {} sessions",
                      options.start_session, data.session_households.size());
  }
  const char* evaluation_days = options.validation_days > 0 ? "validation" : "test";
  for (std::size_t k = 0; k < data.session_households.size(); ++k) {
    const scene::Household& household = data.household(static_cast<std::int32_t>(k));
    data.sessions.push_back(learn::session_samples(household, static_cast<std::int32_t>(k)));
    if (data.sessions.back().empty() || household.test.empty()) {
      return make_error(ErrorCode::kConfig, "{}: {} has no training samples or no {} days",
                        data_dir.string(), household.name, evaluation_days);
    }
    spdlog::info("LS{} = {}: {} train samples, {} {} samples", k, household.name,
                 count_samples(household.train), count_samples(household.test), evaluation_days);
  }
  spdlog::info(
      "{}: N = {}, {} evaluated nodes, loaded in {}", data_dir.string(),
      data.dataset.vocabulary.size(), data.model_mask.n_evaluated(),
      format_duration(
          std::chrono::duration<double>(std::chrono::steady_clock::now() - load_start).count()));

  json experiment{{"horizon_min", options.horizon_min},
                  {"data_dir", fs::absolute(data_dir).string()}};
  if (Status status = write_json(options.out_dir / "experiment.json", experiment); !status) {
    return status;
  }
  if (options.baselines) {
    if (Status status = run_baselines(options, data); !status) return status;
  }
  // Strategy by strategy, seed by seed: a long run has a complete strategy's first seed early.
  for (const std::string& preset : options.strategies) {
    for (const SeedRun& seed_run : seed_runs(options)) {
      RunOptions seeded = options;
      seeded.seed = seed_run.seed;
      StrategyRun run(seeded, data, preset, *strategy_config(seeded, preset), seed_run.dir);
      if (Status status = run.run(); !status) return status;
    }
  }
  ReportOptions report;
  report.out_dir = options.out_dir;
  report.horizon_min = options.horizon_min;
  return options.report ? write_report(report) : ok_status();
}

}  // namespace streak::experiment
