// SPDX-License-Identifier: Apache-2.0
// streak-launch: runs the five services as separate processes on this host, watches them over
// DDS like any subscriber would, prints the predictions the robot would act on, stops and reaps
// every process it started whatever happens, and ends with the evaluation tables of the models
// the trainer checkpointed (streak-experiment evaluate) and the memory per session (SQLite).
// Secured by default: the DDS Security folder (CA, identities, permissions) is made on the first
// run into OUT/security, and every participant, ours included, uses its identity of it.
// deploy/run.sh calls it.
#include <cstdlib>
#include <thread>

#include <spdlog/spdlog.h>

#include "child_process.hpp"
#include "service_args.hpp"
#include "streak/dds/service_main.hpp"
#include "streak/learn/strategy_options.hpp"
#include "streak/scene/dataset.hpp"
#include "streak/scene/synthetic.hpp"
#include "watcher.hpp"

namespace {

namespace fs = std::filesystem;
using streak::Status;
namespace sdds = streak::dds;
namespace launch = streak::launch;

struct LaunchOptions {
  fs::path bin_dir;              // build tree holding the executables
  fs::path out_dir = "out/run";  // logs, database, checkpoints, generated data
  // data_dir empty: generate the embedded synthetic households; households empty: all of them.
  launch::PipelineSettings pipeline;
  int predictions_per_model = 5;
  bool insecure = false;  // no DDS Security: any participant on the domain may read and publish
  sdds::CommonOptions common;
};

fs::path executable(const LaunchOptions& options, const std::string& dir, const std::string& name) {
  return options.bin_dir / dir / name / ("streak-" + name);
}

// Runs a command in the foreground with the launcher's stdout (the final tables).
Status run_foreground(const std::vector<std::string>& argv) {
  std::string command;
  for (const auto& arg : argv) command += "'" + arg + "' ";
  if (std::system(command.c_str()) != 0) {
    return streak::make_error(streak::ErrorCode::kState, "failed: {}", command);
  }
  return streak::ok_status();
}

// The security folder of the run: --security DIR, else OUT/security. make-certs.sh only makes
// what is missing, so the first run makes the CA and the identities and later runs keep them.
Status prepare_security(LaunchOptions& options) {
  auto& security = options.common.dds.security;
  if (options.insecure) {
    security.dir.clear();
    spdlog::warn(
        "DDS Security off (--insecure): any participant on the domain may join, read "
        "and publish");
    return streak::ok_status();
  }
  if (security.dir.empty()) security.dir = (options.out_dir / "security").string();
  const fs::path tools = options.bin_dir / "tools" / "security";
  if (auto made = run_foreground({"bash", (tools / "make-certs.sh").string(), "--tool",
                                  (tools / "streak-security").string(), security.dir});
      !made) {
    return made;
  }
  spdlog::info("DDS Security on: identities in {}", security.dir);
  return streak::ok_status();
}

class Pipeline {
 public:
  explicit Pipeline(const LaunchOptions& options) : options_(options) {}
  ~Pipeline() { stop_all(); }

  Status start(const std::string& name, std::vector<std::string> args) {
    std::vector<std::string> argv{executable(options_, "services", name).string()};
    argv.insert(argv.end(), args.begin(), args.end());
    for (const std::string& arg :
         {std::string("--domain"), std::to_string(options_.common.dds.domain_id),
          std::string("--transport"), options_.common.transport}) {
      argv.push_back(arg);
    }
    // Each service takes the identity of its own name (not an inherited STREAK_IDENTITY).
    argv.insert(argv.end(), {"--security", options_.common.dds.security.dir, "--identity", name});
    if (!options_.common.peers.empty()) argv.insert(argv.end(), {"--peers", options_.common.peers});
    if (const std::string& server = options_.common.dds.discovery_server; !server.empty()) {
      argv.insert(argv.end(), {"--discovery-server", server});
    }
    const fs::path log = options_.out_dir / "logs" / (name + ".log");
    auto child = launch::ChildProcess::spawn(name, argv, log);
    if (!child) return child.error();
    spdlog::info("started streak-{} (pid {}), log {}", name, child->pid(), log.string());
    children_.push_back(std::move(*child));
    return streak::ok_status();
  }

  // An error if a child failed; true once `name` exited 0.
  streak::Result<bool> exited(const std::string& name) {
    bool done = false;
    for (auto& child : children_) {
      const auto code = child.poll();
      if (code && *code != 0) {
        return streak::make_error(streak::ErrorCode::kState,
                                  "streak-{} failed with exit code {} (see its log)", child.name(),
                                  *code);
      }
      if (child.name() == name) done = code.has_value();
    }
    return done;
  }

  void stop_all() {
    for (auto& child : children_) {
      const int code = child.stop();
      spdlog::info("streak-{} stopped (exit code {})", child.name(), code);
    }
    children_.clear();
  }

 private:
  const LaunchOptions& options_;
  std::vector<launch::ChildProcess> children_;
};

Status launch_pipeline(LaunchOptions& options) {
  if (auto applied = sdds::apply_common_options(options.common); !applied) return applied;
  fs::remove_all(options.out_dir / "checkpoints");
  fs::remove(options.out_dir / "buffer.db");
  fs::remove(options.out_dir / "buffer.db-wal");
  fs::remove(options.out_dir / "buffer.db-shm");
  fs::create_directories(options.out_dir / "logs");
  if (auto secured = prepare_security(options); !secured) return secured;
  launch::PipelineSettings& settings = options.pipeline;
  if (settings.data_dir.empty()) {
    const fs::path generated = options.out_dir / "data";
    spdlog::info("generating the embedded synthetic households into {}", generated.string());
    if (auto written = streak::scene::write_synthetic_dataset(generated, {}); !written) {
      return written;
    }
    settings.data_dir = generated.string();
  }
  auto source = streak::scene::DatasetSource::open(settings.data_dir);
  if (!source) return source.error();
  if (settings.households.empty()) settings.households = source->household_names();
  const auto n_sessions = static_cast<std::uint32_t>(settings.households.size());

  auto ctx = sdds::ServiceContext::create(options.common.dds);
  if (!ctx) return ctx.error();
  launch::Watcher watcher(source->vocabulary(), options.predictions_per_model);
  if (auto opened = watcher.open(**ctx); !opened) return opened;

  const auto started = std::chrono::steady_clock::now();
  const std::string db = (options.out_dir / "buffer.db").string();
  settings.db_path = db;
  settings.checkpoint_dir = (options.out_dir / "checkpoints").string();
  Pipeline pipeline(options);
  for (const launch::ServiceCommand& service : launch::service_commands(settings)) {
    if (auto s = pipeline.start(service.name, service.args); !s) return s;
  }

  // Done when the stream is through and the model of the last session is out.
  const auto& stop = sdds::stop_requested();
  while (!stop) {
    auto ingest_done = pipeline.exited("ingest");
    if (!ingest_done) return ingest_done.error();
    if (*ingest_done && watcher.newest_model() >= n_sessions) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  // The predictor answers every state tick; with a model a tick costs a 12-step rollout, so it
  // may still be working through the last test days.
  const auto predictions_deadline = std::chrono::steady_clock::now() + std::chrono::minutes(10);
  while (!stop && watcher.n_predictions() < watcher.n_states() &&
         std::chrono::steady_clock::now() < predictions_deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  pipeline.stop_all();
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  if (stop) return streak::make_error(streak::ErrorCode::kState, "interrupted");
  spdlog::info(
      "pipeline done in {:.1f} s: {} sessions, model version {}, {} predictions for {} "
      "state ticks, {} rejects",
      seconds, watcher.n_sessions_streamed(), watcher.newest_model(), watcher.n_predictions(),
      watcher.n_states(), watcher.n_rejects());

  std::printf("\n## Memory buffer per session (SQLite %s)\n\n", db.c_str());
  std::fflush(stdout);
  if (auto shown = run_foreground(
          {executable(options, "services", "buffer").string(), "--inspect", "--db", db});
      !shown) {
    return shown;
  }
  // The evaluation tables after every session, on the test days of the households seen so far.
  for (std::uint32_t k = 0; k < n_sessions; ++k) {
    std::printf("\n## After learning session %u\n\n", k);
    std::fflush(stdout);
    std::vector<std::string> argv{
        (options.bin_dir / "tools" / "experiment" / "streak-experiment").string(),
        "evaluate",
        "--checkpoint",
        (options.out_dir / "checkpoints" / fmt::format("session_{}", k)).string(),
        "--data",
        settings.data_dir};
    for (std::uint32_t j = 0; j <= k; ++j) {
      argv.push_back("--households");
      argv.push_back(std::to_string(j));
    }
    if (auto shown = run_foreground(argv); !shown) return shown;
  }
  return streak::ok_status();
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "Runs the five STREAK services as separate processes, watches them over DDS and "
      "prints the evaluation tables.",
      "streak-launch"};
  LaunchOptions options;
  options.common.transport = "shm";
  sdds::add_common_options(app, options.common, "launch", "echo");
  app.add_option("--bin", options.bin_dir, "build directory with the executables")->required();
  app.add_option("--out", options.out_dir, "logs, database, checkpoints")->capture_default_str();
  launch::PipelineSettings& pipeline = options.pipeline;
  app.add_option("--data", pipeline.data_dir,
                 "dataset directory (default: generate the embedded synthetic households)");
  app.add_option("--households", pipeline.households, "households in session order")
      ->delimiter(',');
  app.add_option("--strategy", pipeline.strategy, "streak, streak-paper, finetuned or joint")
      ->capture_default_str();
  app.add_option("--epochs", pipeline.epochs, "epochs per session")->capture_default_str();
  app.add_option("--seed", pipeline.seed, "the trainer's seed")->capture_default_str();
  streak::learn::add_strategy_options(app, pipeline.learning);
  app.add_option("--realtime", pipeline.realtime, "ingest pace: 0 full speed, F x real time")
      ->capture_default_str();
  app.add_option("--show-predictions", options.predictions_per_model,
                 "predictions printed per model version")
      ->capture_default_str();
  app.add_flag("--insecure", options.insecure,
               "run without DDS Security (any participant on the domain may read and publish)");
  const int code = streak::dds::run_main(app, argc, argv, [&] { return launch_pipeline(options); });
  // Segments of killed processes stay in /dev/shm; only zombie segments are removed.
  if (std::system("fastdds shm clean > /dev/null 2>&1") != 0) spdlog::debug("shm clean failed");
  return code;
}
