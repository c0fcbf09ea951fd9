// SPDX-License-Identifier: Apache-2.0
// streak-launch: runs the pipeline's services as separate processes on this host, watches them
// over DDS like any subscriber would (session progress, rejects), and stops and reaps every
// process it started, whatever happens. deploy/run.sh calls it.
#include <cstdlib>
#include <mutex>
#include <thread>

#include <spdlog/spdlog.h>

#include "child_process.hpp"
#include "streak/dds/reader.hpp"
#include "streak/dds/service_main.hpp"
#include "streak/scene/dataset.hpp"
#include "streak/scene/synthetic.hpp"

namespace {

namespace fs = std::filesystem;
using streak::Status;
namespace sdds = streak::dds;
namespace launch = streak::launch;

struct LaunchOptions {
  fs::path bin_dir;                  // build tree holding the service executables
  fs::path out_dir = "out/run";      // logs, databases, checkpoints, generated data
  std::string data_dir;              // empty: generate the embedded synthetic households
  std::vector<std::string> households;
  sdds::CommonOptions common;
};

// The executable of a service under the build tree.
fs::path executable(const LaunchOptions& options, const std::string& service) {
  return options.bin_dir / "services" / service / ("streak-" + service);
}

std::vector<std::string> dds_args(const LaunchOptions& options) {
  return {"--domain", std::to_string(options.common.dds.domain_id), "--transport",
          options.common.transport};
}

// Prints what the pipeline reports over DDS: one line per finished session, each reject.
class Watcher {
 public:
  Status open(sdds::ServiceContext& ctx) {
    auto events = sdds::Reader<streak::msg::SessionEventPubSubType>::create(
        ctx, sdds::topics::kSampleEvents, [this](streak::msg::SessionEvent&& e) { on_event(e); });
    if (!events) return events.error();
    events_ = std::move(*events);
    auto rejects = sdds::Reader<streak::msg::RejectPubSubType>::create(
        ctx, sdds::topics::kRejects, [](streak::msg::Reject&& r) {
          spdlog::warn("reject by {}: {}: {}", r.service(), r.source(), r.reason());
        });
    if (!rejects) return rejects.error();
    rejects_ = std::move(*rejects);
    return streak::ok_status();
  }
  int n_sessions_done() const { return n_sessions_done_; }

 private:
  void on_event(const streak::msg::SessionEvent& event) {
    if (event.kind() == streak::msg::SESSION_END) {
      spdlog::info("session {} ({}) streamed: {} train days, {} train samples", event.session(),
                   event.household(), event.n_train_days(), event.n_items());
      ++n_sessions_done_;
    }
  }
  std::unique_ptr<sdds::Reader<streak::msg::SessionEventPubSubType>> events_;
  std::unique_ptr<sdds::Reader<streak::msg::RejectPubSubType>> rejects_;
  std::atomic<int> n_sessions_done_{0};
};

Status launch_pipeline(LaunchOptions& options) {
  if (auto applied = sdds::apply_common_options(options.common); !applied) return applied;
  fs::create_directories(options.out_dir / "logs");
  if (options.data_dir.empty()) {
    const fs::path generated = options.out_dir / "data";
    spdlog::info("generating the embedded synthetic households into {}", generated.string());
    if (auto written = streak::scene::write_synthetic_dataset(generated, {}); !written) {
      return written;
    }
    options.data_dir = generated.string();
  }
  auto source = streak::scene::DatasetSource::open(options.data_dir);
  if (!source) return source.error();
  std::vector<std::string> households = options.households;
  if (households.empty()) households = source->household_names();

  auto ctx = sdds::ServiceContext::create(options.common.dds);
  if (!ctx) return ctx.error();
  Watcher watcher;
  if (auto opened = watcher.open(**ctx); !opened) return opened;

  std::vector<launch::ChildProcess> children;
  auto start = [&](const std::string& service, std::vector<std::string> args) -> Status {
    std::vector<std::string> argv{executable(options, service).string()};
    argv.insert(argv.end(), args.begin(), args.end());
    const auto common = dds_args(options);
    argv.insert(argv.end(), common.begin(), common.end());
    auto child = launch::ChildProcess::spawn(service, argv,
                                             options.out_dir / "logs" / (service + ".log"));
    if (!child) return child.error();
    spdlog::info("started streak-{} (pid {}), log {}", service, child->pid(),
                 (options.out_dir / "logs" / (service + ".log")).string());
    children.push_back(std::move(*child));
    return streak::ok_status();
  };
  std::string household_list;
  for (const auto& h : households) household_list += (household_list.empty() ? "" : ",") + h;
  const auto n_sessions = std::to_string(households.size());
  if (auto s = start("graph", {"--data", options.data_dir, "--exit-after-sessions", n_sessions});
      !s) {
    return s;
  }
  std::vector<std::string> ingest_args{"--data", options.data_dir};
  for (const auto& h : households) {
    ingest_args.push_back("--households");
    ingest_args.push_back(h);
  }
  if (auto s = start("ingest", ingest_args); !s) return s;

  const auto& stop = sdds::stop_requested();
  Status result = streak::ok_status();
  while (!stop) {
    bool all_done = true;
    for (auto& child : children) {
      const auto code = child.poll();
      if (code && *code != 0) {
        result = streak::make_error(streak::ErrorCode::kState, "streak-{} failed with exit code {}"
                                    " (see its log)", child.name(), *code);
      }
      all_done = all_done && code.has_value();
    }
    if (all_done || !result) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  for (auto& child : children) {
    const int code = child.stop();
    spdlog::info("streak-{} ended with exit code {}", child.name(), code);
  }
  spdlog::info("{} of {} sessions streamed through the pipeline", watcher.n_sessions_done(),
               households.size());
  return result;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Runs the STREAK services as separate processes and watches them over DDS.",
               "streak-launch"};
  LaunchOptions options;
  options.common.transport = "shm";
  sdds::add_common_options(app, options.common, "launch");
  app.add_option("--bin", options.bin_dir, "build directory with the service executables")
      ->required();
  app.add_option("--out", options.out_dir, "logs, databases, checkpoints")->capture_default_str();
  app.add_option("--data", options.data_dir,
                 "dataset directory (default: generate the embedded synthetic households)");
  app.add_option("--households", options.households, "households in session order")
      ->delimiter(',');
  const int code = sdds::run_main(app, argc, argv, [&] { return launch_pipeline(options); });
  // Segments of killed processes stay in /dev/shm; only zombie segments are removed.
  if (std::system("fastdds shm clean > /dev/null 2>&1") != 0) spdlog::debug("shm clean failed");
  return code;
}
