// SPDX-License-Identifier: Apache-2.0
// Hostile peers against the secured pipeline: streak-launch runs the five services as processes
// with DDS Security (certificates made at test time by the project's script, the launcher's
// supervisor and peer watchdog on) while something hostile shares the domain, each test on its own
// (201-204). Every run must end as an undisturbed one: exit 0, and the final weights and the
// buffer's memory equal the offline learning core's bit for bit.
//  - a participant without certificates announces streak-train's GUID prefix (test-spoofer, from
//    another process, having read it from discovery);
//  - participants join and leave a hundred times during the run (ninety without certificates, ten
//    with the echo identity: each a handshake);
//  - live: a robot identity limited to household1 reports an object of household0 and sends a
//    clock tick a year ahead (the household is dropped by the reader, the tick refused by ingest);
//  - writers let in by a permissions mistake (robot certificates with the permissions of the
//    train and the buffer roles) and a second train and buffer identity send a huge snapshot
//    version and a huge consumer position.
#include <atomic>
#include <thread>

#include "child_process.hpp"
#include "launch_run.hpp"
#include "live_script.hpp"
#include "security_fixture.hpp"
#include "streak/learn/model_mask.hpp"
#include "streak/model/param_layout.hpp"
#include "synthetic_fixture.hpp"

namespace streak {
namespace {

using testing::Collector;
using testing::wait_until;

constexpr auto kWait = std::chrono::seconds(60);

// A writer on `topic` that wrote `message`; null (and a failure) if it could not.
template <class TypeSupportT>
std::shared_ptr<void> write_kept(dds::ServiceContext& ctx, const dds::TopicDef<TypeSupportT>& topic,
                                 const typename TypeSupportT::type& message) {
  auto writer = dds::Writer<TypeSupportT>::create(ctx, topic);
  if (!writer) {
    ADD_FAILURE() << topic.name << ": " << writer.error().message;
    return nullptr;
  }
  if (!(*writer)->write(message).ok()) {
    ADD_FAILURE() << topic.name << ": not written";
    return nullptr;
  }
  return std::shared_ptr<dds::Writer<TypeSupportT>>(std::move(*writer));
}

class HostileTest : public ::testing::Test {
 protected:
  // The run's security folder with the pipeline's identities and `extra` ones.
  void make_security(const std::string& extra = "") {
    Status made = testing::make_certs(security());
    if (made && !extra.empty()) made = testing::make_certs(security(), "", extra);
    ASSERT_TRUE(made.ok()) << made.error().message;
  }
  std::filesystem::path security() const { return dir_.path() / "security"; }
  std::filesystem::path out() const { return dir_.path() / "out"; }

  // A participant of the test with `identity` of `folder` (the run's security folder by default).
  std::unique_ptr<dds::ServiceContext> participant(int domain, const std::string& identity,
                                                   const std::filesystem::path& folder = {}) {
    return testing::participant(domain, folder.empty() ? security() : folder, identity);
  }

  // streak-launch, secured with the run's folder and a 5 s peer timeout, with `args`; it must end
  // with 0.
  void launch(int domain, std::vector<std::string> args) {
    args.insert(args.begin(),
                {"--security", security().string(), "--peer-timeout", "5", "--realtime", "60000"});
    testing::run_launch(domain, dir_, args, run_);
    if (HasFatalFailure()) return;
    ASSERT_EQ(run_.code.value_or(-1), 0) << run_.output;
  }

  // The dataset-mode result is the offline core's on the same data, seed and settings.
  void expect_offline_result() {
    testing::OfflineLearning offline;
    testing::learn_offline(dataset_, testing::launch_config(), offline);
    if (HasFatalFailure()) return;
    testing::expect_offline_result(out(), dataset_.households.size(),
                                   static_cast<std::int32_t>(dataset_.vocabulary.size()), offline);
  }

  void write_dataset(std::int32_t n_households, std::int32_t n_train, std::int32_t n_test) {
    auto dataset = testing::write_synthetic(dir_.path() / "data", n_households, n_train, n_test);
    ASSERT_TRUE(dataset.ok()) << dataset.error().message;
    dataset_ = std::move(*dataset);
  }

  testing::TempDir dir_;
  scene::Dataset dataset_;
  testing::LaunchRun run_;
};

TEST_F(HostileTest, AParticipantSpoofingTrainsGuidPrefixCostsARestartAndNothingElse) {
  constexpr int kDomain = 201;
  write_dataset(3, 2, 1);
  make_security();
  if (HasFatalFailure()) return;
  auto spoofer = launch::ChildProcess::spawn(
      "spoofer", {STREAK_SPOOFER, std::to_string(kDomain), "name:streak-train"},
      dir_.path() / "spoofer.log");
  ASSERT_TRUE(spoofer.ok()) << spoofer.error().message;
  // It strikes as soon as train is up and leaves again: what cuts train's authenticated pairs.
  std::atomic<bool> ended{false};
  std::thread leave([&] {
    const auto log = dir_.path() / "spoofer.log";
    if (wait_until(
            [&] {
              return ended || testing::read_text(log).find("announcing") != std::string::npos;
            },
            kWait) &&
        !ended) {
      spoofer->stop();
    }
  });
  launch(kDomain, {});
  ended = true;
  leave.join();
  if (HasFatalFailure()) return;
  const std::string spoofed = testing::read_text(dir_.path() / "spoofer.log");
  EXPECT_NE(spoofed.find("announcing"), std::string::npos) << "the spoofer never struck:\n"
                                                           << spoofed << "\n"
                                                           << run_.output;
  expect_offline_result();
}

TEST_F(HostileTest, ParticipantsJoiningAndLeavingAHundredTimesLoseNothing) {
  constexpr int kDomain = 202;
  write_dataset(3, 2, 1);
  make_security();
  if (HasFatalFailure()) return;
  std::atomic<bool> stop{false};
  std::atomic<int> n_joined{0};
  std::thread churn([&] {
    for (int k = 0; k < 100 && !stop; ++k, ++n_joined) {
      if (k % 10 == 9) {
        EXPECT_TRUE(participant(kDomain, "echo"));
      } else {
        EXPECT_TRUE(testing::loopback_context(kDomain, "test-churn"));
      }
    }
  });
  launch(kDomain, {});
  stop = true;
  churn.join();
  if (HasFatalFailure()) return;
  EXPECT_EQ(n_joined.load(), 100) << "the run ended before the churn did";
  expect_offline_result();
}

TEST_F(HostileTest, ARobotReportingAnotherHouseholdAndAFarFutureClockChangesNothing) {
  constexpr int kDomain = 203;
  write_dataset(2, 4, 0);
  make_security("hall-robot:robot:household1");
  if (HasFatalFailure()) return;
  std::vector<scene::Household> sessions;
  testing::launcher_live_sessions(dataset_, dir_.path() / "data", sessions);
  if (HasFatalFailure()) return;

  auto probe = participant(kDomain, "echo");
  auto hostile = participant(kDomain, "hall-robot");
  ASSERT_TRUE(probe && hostile);
  Collector<msg::RobotObservationPubSubType> reports(*probe, dds::topics::kRawObservations);
  Collector<msg::RejectPubSubType> rejects(*probe, dds::topics::kRejects);
  auto forged_reports =
      dds::Writer<msg::RobotObservationPubSubType>::create(*hostile, dds::topics::kRawObservations);
  auto forged_clock = dds::Writer<msg::RobotClockPubSubType>::create(*hostile, dds::topics::kClock);
  ASSERT_TRUE(forged_reports.ok() && forged_clock.ok());
  std::atomic<bool> struck{false};
  std::atomic<bool> ended{false};
  std::thread strike([&] {
    // Once ingest (and the probe) read the hostile robot and the robot reported household0: the
    // same object moved where another report put another object, a second later; and robot time
    // a year ahead. On a loaded machine the handshake with ingest can take seconds: striking
    // before it, the forgeries could come after the robot's last input, and a leap nothing
    // follows is neither taken nor refused.
    if (!(*forged_reports)->wait_for_readers(2, kWait) ||  // ingest and the probe
        !(*forged_clock)->wait_for_readers(1, kWait)) {    // ingest alone
      return;
    }
    if (!wait_until([&] { return reports.size() >= 2 || ended; }, kWait) || ended) return;
    const auto seen = reports.items();
    msg::RobotObservation moved = seen[0];
    moved.location_id(seen[1].location_id());
    moved.stamp_s(seen[1].stamp_s() + 1.0);
    moved.seq(seen[1].seq() + 1);
    msg::RobotClock ahead;
    ahead.stamp_s(seen[1].stamp_s() + 365 * 86400.0);
    struck = (*forged_reports)->write(moved).ok() && (*forged_clock)->write(ahead).ok();
  });
  launch(kDomain, {"--live", "--days-per-session", "2", "--robot-realtime", "20000"});
  ended = true;
  strike.join();
  if (HasFatalFailure()) return;
  ASSERT_TRUE(struck)
      << "the hostile robot never struck (not read by ingest while the robot played)";
  const std::string ingest_log = testing::read_text(out() / "logs" / "ingest.log");
  EXPECT_NE(ingest_log.find("certificate does not name household 'household0'"), std::string::npos)
      << ingest_log;
  bool refused = false;
  for (const auto& reject : rejects.items()) {
    refused |= reject.topic() == dds::topics::kClock.name &&
               reject.reason().find("not confirmed") != std::string::npos;
  }
  EXPECT_TRUE(refused) << "the year-ahead tick was not refused";

  testing::OfflineLearning offline;
  testing::learn_sessions_offline(dataset_.vocabulary, sessions, testing::launch_config(), offline);
  if (HasFatalFailure()) return;
  testing::expect_offline_result(out(), sessions.size(),
                                 static_cast<std::int32_t>(dataset_.vocabulary.size()), offline);
}

TEST_F(HostileTest, MisissuedAndSecondIdentitiesSendingHugeVersionsAndPositionsChangeNothing) {
  constexpr int kDomain = 204;
  write_dataset(3, 2, 1);
  // stale-train and stale-buffer: certificates of the right roles (a replica left running, or a
  // key that leaked); misissued-*: robot certificates given other roles' permissions, kept out of
  // the run's folder so that its make-certs run does not regenerate them.
  make_security(
      "stale-train:train stale-buffer:buffer misissued-train:robot misissued-buffer:robot");
  if (HasFatalFailure()) return;
  const std::filesystem::path exported = dir_.path() / "exported";
  auto made =
      testing::run_make_certs(fmt::format("--export '{}' '{}' misissued-train misissued-buffer",
                                          exported.string(), security().string()));
  ASSERT_TRUE(made.ok()) << made.error().message;
  for (const char* role : {"train", "buffer"}) {
    const std::string name = fmt::format("misissued-{}", role);
    const std::filesystem::path id = exported / name / name;
    auto xml = testing::command_output(fmt::format(
        "subject=$(openssl x509 -in '{0}/cert.pem' -noout -subject -nameopt RFC2253) && "
        "'{1}' permissions --identity {2} --role {3} --subject \"${{subject#subject=}}\" "
        "--not-before 2020-01-01T00:00:00 --not-after 2100-01-01T00:00:00 > '{0}/permissions.xml'",
        id.string(), STREAK_SECURITY_TOOL, name, role));
    ASSERT_TRUE(xml.ok()) << xml.error().message;
    ASSERT_TRUE(
        testing::sign_with_ca(security(), id / "permissions.xml", id / "permissions.p7s").ok());
  }

  const auto n_params =
      model::ParamLayout(static_cast<std::int32_t>(dataset_.vocabulary.size())).n_params();
  msg::ModelSnapshot snapshot;  // v60000 of session 59999: its version is its session + 1
  snapshot.version(60'000);
  snapshot.session(59'999);
  snapshot.strategy("streak");
  snapshot.n_nodes(static_cast<std::uint32_t>(dataset_.vocabulary.size()));
  snapshot.hidden(model::kHidden);
  snapshot.parameters(std::vector<float>(static_cast<std::size_t>(n_params), 0.0F));
  msg::StreamPosition position;
  position.consumer("buffer");
  position.run_id(1);
  position.next_seq(std::uint64_t{1} << 62);
  position.session(59'999);
  position.household("household0");

  std::vector<std::unique_ptr<dds::ServiceContext>> hostiles;
  std::vector<std::shared_ptr<void>> writers;  // kept for the run: what they wrote is durable
  for (const std::string name :
       {"stale-train", "misissued-train", "stale-buffer", "misissued-buffer"}) {
    const bool misissued = name.starts_with("misissued");
    hostiles.push_back(participant(kDomain, name, misissued ? exported / name : security()));
    ASSERT_TRUE(hostiles.back());
    writers.push_back(name.ends_with("train")
                          ? write_kept(*hostiles.back(), dds::topics::kModelSnapshots, snapshot)
                          : write_kept(*hostiles.back(), dds::topics::kBufferPosition, position));
    ASSERT_TRUE(writers.back()) << name;
  }
  launch(kDomain, {});
  if (HasFatalFailure()) return;
  // Every test-day tick was answered by the model trained on its household, not the forged one.
  EXPECT_NE(run_.output.find(" 0 not by their session's model"), std::string::npos) << run_.output;
  const std::string ingest_log = testing::read_text(out() / "logs" / "ingest.log");
  EXPECT_NE(ingest_log.find("the stream has 3 sessions"), std::string::npos) << ingest_log;
  expect_offline_result();
}

}  // namespace
}  // namespace streak
