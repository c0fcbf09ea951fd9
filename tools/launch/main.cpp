// SPDX-License-Identifier: Apache-2.0
// streak-launch: runs the five services as separate processes on this host, watches them over
// DDS like any subscriber would, prints the predictions the robot would act on, stops and reaps
// every process it started whatever happens, and ends with the evaluation tables of the models
// the trainer checkpointed (streak-experiment evaluate) and the memory per session (SQLite).
// Secured by default: the DDS Security folder (CA, identities, permissions) is made on the first
// run into OUT/security, and every participant, ours included, uses its identity of it.
// Supervised: a service that crashes is restarted (Supervisor) and the run completes; a stall
// (nothing new for a minute) is reported with what each service says it waits on. --chaos SEED
// SIGKILLs each service once at a seeded moment (the chaos test).
// deploy/run.sh calls it.
#include <algorithm>
#include <cstdlib>
#include <optional>
#include <random>
#include <set>
#include <thread>

#include <spdlog/spdlog.h>

#include "service_args.hpp"
#include "streak/dds/model_version.hpp"
#include "streak/dds/service_main.hpp"
#include "streak/learn/strategy_options.hpp"
#include "streak/scene/dataset.hpp"
#include "streak/scene/synthetic.hpp"
#include "supervisor.hpp"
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
  int max_restarts = 10;  // per service
  std::optional<std::uint64_t> chaos_seed;  // SIGKILL each service once, at a seeded moment
  double chaos_window_s = 20.0;             // ... within this many seconds of the start
  // The run fails, saying what it still waits for, after this long without anything new.
  double stall_timeout_s = 600.0;
  sdds::CommonOptions common;
};

// When --chaos kills which service: one moment per service, uniform in [1 s, window).
std::vector<std::pair<double, std::string>> chaos_plan(std::uint64_t seed, double window_s,
                                                       const std::vector<std::string>& names) {
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> moment(1.0, std::max(window_s, 1.0));
  std::vector<std::pair<double, std::string>> plan;
  for (const std::string& name : names) plan.emplace_back(moment(random), name);
  std::sort(plan.begin(), plan.end());
  return plan;
}

fs::path executable(const LaunchOptions& options, const std::string& dir, const std::string& name) {
  std::string file = name;
  std::replace(file.begin(), file.end(), '_', '-');  // tools/robot_sim/streak-robot-sim
  return options.bin_dir / dir / name / ("streak-" + file);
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
  // The permissions name the topics as the services will (--naming); make-certs.sh re-signs them
  // when a run switches the naming.
  if (auto made = run_foreground({"bash", (tools / "make-certs.sh").string(), "--tool",
                                  (tools / "streak-security").string(), "--naming",
                                  options.common.naming, security.dir});
      !made) {
    return made;
  }
  spdlog::info("DDS Security on: identities in {}", security.dir);
  return streak::ok_status();
}

// The command line of one service: its own arguments and the DDS flags every service takes.
std::vector<std::string> service_argv(const LaunchOptions& options, const std::string& name,
                                      const std::vector<std::string>& args) {
  const bool robot = name == "robot-sim";  // the simulated robot, a tool with the robot's role
  std::vector<std::string> argv{robot ? executable(options, "tools", "robot_sim").string()
                                      : executable(options, "services", name).string()};
  argv.insert(argv.end(), args.begin(), args.end());
  for (const std::string& arg :
       {std::string("--domain"), std::to_string(options.common.dds.domain_id),
        std::string("--transport"), options.common.transport, std::string("--naming"),
        options.common.naming}) {
    argv.push_back(arg);
  }
  // Each service takes the identity of its own name (not an inherited STREAK_IDENTITY).
  argv.insert(argv.end(), {"--security", options.common.dds.security.dir, "--identity",
                           robot ? std::string("robot") : name, "--peer-timeout",
                           fmt::format("{}", options.common.peer_timeout_s)});
  if (!options.common.peers.empty()) argv.insert(argv.end(), {"--peers", options.common.peers});
  if (const std::string& server = options.common.dds.discovery_server; !server.empty()) {
    argv.insert(argv.end(), {"--discovery-server", server});
  }
  return argv;
}

Status launch_pipeline(LaunchOptions& options) {
  if (auto applied = sdds::apply_common_options(options.common); !applied) return applied;
  fs::remove_all(options.out_dir / "checkpoints");
  for (const char* owned :
       {"buffer.db", "buffer.db-wal", "buffer.db-shm", "graph-state.json", "predict-state.json",
        "predict-scores.db", "predict-scores.db-wal", "predict-scores.db-shm", "ingest-live.sqlite",
        "ingest-live.sqlite-wal", "ingest-live.sqlite-shm"}) {
    fs::remove(options.out_dir / owned);
  }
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
  // The last session's model ends a dataset run.
  const auto final_model =
      static_cast<std::uint32_t>(sdds::model_version_for(std::int64_t{n_sessions} - 1));

  auto ctx = sdds::ServiceContext::create(options.common.dds);
  if (!ctx) return ctx.error();
  launch::Watcher watcher(source->vocabulary(), options.predictions_per_model);
  if (auto opened = watcher.open(**ctx); !opened) return opened;

  const auto started = std::chrono::steady_clock::now();
  const std::string db = (options.out_dir / "buffer.db").string();
  settings.db_path = db;
  settings.checkpoint_dir = (options.out_dir / "checkpoints").string();
  settings.graph_state = (options.out_dir / "graph-state.json").string();
  settings.predict_state = (options.out_dir / "predict-state.json").string();
  settings.predict_scores = (options.out_dir / "predict-scores.db").string();
  settings.live.ingest_state = (options.out_dir / "ingest-live.sqlite").string();
  launch::Supervisor supervisor(options.max_restarts);
  std::vector<std::string> names;
  for (const launch::ServiceCommand& service : launch::service_commands(settings)) {
    const fs::path log = options.out_dir / "logs" / (service.name + ".log");
    if (auto s =
            supervisor.start(service.name, service_argv(options, service.name, service.args), log);
        !s) {
      return s;
    }
    names.push_back(service.name);
  }
  auto chaos = options.chaos_seed ? chaos_plan(*options.chaos_seed, options.chaos_window_s, names)
                                  : std::vector<std::pair<double, std::string>>{};
  for (const auto& [at, name] : chaos) {
    spdlog::info("chaos: SIGKILL streak-{} at {:.2f} s", name, at);
  }

  // Done when the stream is through and the model of the last session is out.
  const auto& stop = sdds::stop_requested();
  const auto seconds_since_start = [&started] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  };
  std::size_t n_killed = 0;
  bool stall_reported = false;
  const auto peer_timeout =
      std::chrono::milliseconds(static_cast<std::int64_t>(options.common.peer_timeout_s * 1000));
  std::set<std::string> restarted_for;  // peers of the watcher a service was restarted for
  const auto waiting_for = [&] {
    std::vector<std::string> what;
    if (!supervisor.done(settings.live.on ? "robot-sim" : "ingest")) {
      what.push_back(settings.live.on ? "the robot's run" : "ingest's stream");
    }
    if (watcher.newest_model() < final_model) {
      what.push_back(
          fmt::format("model version {} (newest {})", final_model, watcher.newest_model()));
    }
    if (watcher.n_predictions() < watcher.n_states()) {
      what.push_back(fmt::format("predictions for {} of {} state ticks",
                                 watcher.n_states() - watcher.n_predictions(), watcher.n_states()));
    }
    return fmt::format("{}", fmt::join(what, ", "));
  };
  const auto supervise = [&]() -> Status {
    if (auto polled = supervisor.poll(); !polled) return polled;
    while (n_killed < chaos.size() && seconds_since_start() >= chaos[n_killed].first) {
      supervisor.kill(chaos[n_killed++].second);
    }
    // The services give up on their own peers (PeerWatchdog); a service the watcher never
    // authenticated with is started afresh here.
    const auto watcher_peers = peer_timeout.count() > 0
                                   ? (*ctx)->unauthenticated_peers(peer_timeout)
                                   : std::vector<sdds::ServiceContext::UnauthenticatedPeer>{};
    for (const auto& peer : watcher_peers) {
      const std::string service = peer.name.rfind("streak-", 0) == 0 ? peer.name.substr(7) : "";
      if (std::find(names.begin(), names.end(), service) != names.end() &&
          restarted_for.insert(peer.participant).second) {
        supervisor.restart(service, "the launcher's watcher and it: " + sdds::describe(peer));
      }
    }
    const auto idle = watcher.idle_for();
    if (idle < std::chrono::minutes(1)) {
      stall_reported = false;
    } else if (!stall_reported) {
      stall_reported = true;
      spdlog::warn("nothing new for a minute (waiting for {}); the services say:{}", waiting_for(),
                   watcher.service_report());
    }
    if (idle >
        std::chrono::milliseconds(static_cast<std::int64_t>(options.stall_timeout_s * 1000))) {
      return streak::make_error(streak::ErrorCode::kState,
                                "nothing new for {:.0f} s (--stall-timeout), still waiting for {}; "
                                "the services say:{}",
                                options.stall_timeout_s, waiting_for(), watcher.service_report());
    }
    return streak::ok_status();
  };
  // Live: done when the robot's run is over, every session it closed has its model, and nothing
  // new (states, samples, training progress, models) came for 10 s: ingest had time to take the
  // robot's last input in, and with --await-model it may still hold days for a model.
  std::optional<std::chrono::steady_clock::time_point> robot_done;
  while (!stop) {
    if (auto supervised = supervise(); !supervised) return supervised;
    if (!settings.live.on && supervisor.done("ingest") && watcher.newest_model() >= final_model) {
      break;
    }
    if (settings.live.on && supervisor.done("robot-sim")) {
      if (!robot_done) robot_done = std::chrono::steady_clock::now();
      const int n_closed = watcher.n_sessions_streamed();
      if (std::chrono::steady_clock::now() - *robot_done > std::chrono::seconds(5) &&
          watcher.newest_model() >= static_cast<std::uint32_t>(n_closed) &&
          watcher.idle_for() > std::chrono::seconds(10)) {
        break;
      }
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  // The predictor answers every state tick; with a model a tick costs a 12-step rollout, so it
  // may still be working through the last test days.
  while (!stop && watcher.n_predictions() < watcher.n_states() &&
         watcher.idle_for() < std::chrono::seconds(30)) {
    if (auto supervised = supervise(); !supervised) return supervised;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  supervisor.stop_all();
  std::string restarts;
  for (const std::string& name : names) {
    restarts += fmt::format(" {} {},", name, supervisor.restarts(name));
  }
  spdlog::info("restarts:{} chaos kills {} of {}", restarts, n_killed, chaos.size());
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  if (stop) return streak::make_error(streak::ErrorCode::kState, "interrupted");
  spdlog::info(
      "pipeline done in {:.1f} s: {} sessions, model version {}, {} predictions for {} "
      "state ticks, {} rejects; {} test-day predictions, {} not by their session's model",
      seconds, watcher.n_sessions_streamed(), watcher.newest_model(), watcher.n_predictions(),
      watcher.n_states(), watcher.n_rejects(), watcher.n_test_predictions(),
      watcher.n_test_by_another_model());

  std::printf("\n## Online scores per day (streak/predict/scores, %s)\n\n%s",
              settings.predict_scores.c_str(), watcher.scores().table(settings.live.on).c_str());
  if (watcher.scores().write_plot(options.out_dir / "plots", settings.live.on)) {
    std::printf("\nplot: %s\n", (options.out_dir / "plots" / "day_scores.png").c_str());
  }
  std::printf("\n## Memory buffer per session (SQLite %s)\n\n", db.c_str());
  std::fflush(stdout);
  if (auto shown = run_foreground(
          {executable(options, "services", "buffer").string(), "--inspect", "--db", db});
      !shown) {
    return shown;
  }
  // The evaluation tables after every session, on the test days of the households seen so far
  // (live mode has no test days: every day was scored online above).
  for (std::uint32_t k = 0; k < n_sessions && !settings.live.on; ++k) {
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
  app.add_option("--strategy", pipeline.strategy,
                 "preset: " + streak::learn::strategy_presets_help())
      ->capture_default_str();
  app.add_option("--epochs", pipeline.epochs, "epochs per session")->capture_default_str();
  app.add_option("--seed", pipeline.seed, "the trainer's seed")->capture_default_str();
  streak::learn::add_strategy_options(app, pipeline.learning);
  app.add_option("--realtime", pipeline.realtime, "ingest pace: 0 full speed, F x real time")
      ->capture_default_str();
  auto& live = pipeline.live;
  app.add_flag("--live", live.on,
               "live mode: streak-robot-sim plays the households as a robot (what it sees change, "
               "stamped by its clock); ingest cuts days and learning sessions, every day is "
               "predicted and scored online, then learned from");
  app.add_option("--day-start", live.day_start, "live: local time the days begin, HH:MM")
      ->capture_default_str();
  app.add_option("--days-per-session", live.days_per_session,
                 "live: days of a household per learning session")
      ->capture_default_str();
  app.add_option("--days", live.days, "live: the robot plays train, test or all days")
      ->capture_default_str();
  app.add_option("--max-days", live.max_days, "live: days per household (0: all)")
      ->capture_default_str();
  app.add_option("--robot-realtime", live.factor,
                 "live: the robot's pace, F x real time (0: as fast as ingest takes it)")
      ->capture_default_str();
  app.add_flag("--await-model", live.await_model,
               "live: every day after a session waits for that session's model, whatever the "
               "machine's speed (a reproducible learning curve; a robot would not wait)");
  app.add_option("--show-predictions", options.predictions_per_model,
                 "predictions printed per model version")
      ->capture_default_str();
  app.add_option("--max-restarts", options.max_restarts,
                 "restarts of one crashed service before the run fails")
      ->capture_default_str();
  app.add_option("--chaos", options.chaos_seed,
                 "SIGKILL each service once at a moment drawn with this seed (fault testing)");
  app.add_option("--chaos-window", options.chaos_window_s,
                 "--chaos: the kills fall within this many seconds of the start")
      ->capture_default_str();
  app.add_option("--stall-timeout", options.stall_timeout_s,
                 "fail, saying what the run still waits for, after this many seconds without "
                 "anything new")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  app.add_flag("--insecure", options.insecure,
               "run without DDS Security (any participant on the domain may read and publish)");
  const int code = streak::dds::run_main(app, argc, argv, [&] { return launch_pipeline(options); });
  // Segments of killed processes stay in /dev/shm; only zombie segments are removed.
  if (std::system("fastdds shm clean > /dev/null 2>&1") != 0) spdlog::debug("shm clean failed");
  return code;
}
