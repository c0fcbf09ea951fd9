// SPDX-License-Identifier: Apache-2.0
// DDS Security over loopback, each test on its own domain (170-175, 188-192, 196, 199), with a
// security folder made once per run by the project's script: a permitted writer/reader pair gets
// every sample through; a participant without certificates neither reads nor gets anything through;
// an identity is refused a writer its permissions do not grant (echo may not publish snapshots);
// expired certificates and certificates of another CA are refused, with the reason, before a
// participant exists; and a writer that access control let in by a permissions mistake is still
// dropped by the readers when its certificate's role may not write the topic, and a robot whose
// certificate names its households is read only for them. A participant without
// certificates that announces an authenticated participant's GUID prefix cuts that pair in Fast
// DDS 2.9; the cut pair is named, and a new participant authenticates afresh. A folder exported for
// one identity (make-certs.sh --export, one per container) holds that key and no other, and works.
// A revoked identity (make-certs.sh --revoke) is refused at start, naming the revocation list, and
// a participant started after the revocation never authenticates it; keys are the owner's only;
// identity certificates last 90 days by default; and a second make-certs.sh run regenerates
// permissions and governance that streak-security would now write differently.
#include <algorithm>
#include <atomic>
#include <sstream>
#include <thread>
#include <vector>

#include "child_process.hpp"
#include "dds_test_support.hpp"
#include "security_fixture.hpp"
#include "streak/dds/peer_watchdog.hpp"
#include "streak/dds/writer.hpp"

namespace streak {
namespace {

using testing::Collector;
using testing::wait_until;

constexpr auto kWait = std::chrono::seconds(30);
constexpr std::uint32_t kSamples = 16;

class SecurityTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new testing::TempDir();
    const auto& root = dir_->path();
    // The seven identities, one that expired in 2021, and a graph identity of another CA.
    Status made = testing::make_certs(root / "pipeline");
    if (made) {
      made = testing::make_certs(root / "pipeline", "--start 20200101000000Z --end 20210101000000Z",
                                 "expired:graph");
    }
    if (made) made = testing::make_certs(root / "other", "", "graph");
    if (made) {
      std::filesystem::copy(root / "other" / "graph", root / "pipeline" / "foreign-graph");
    }
    if (made) made = testing::make_certs(root / "pipeline", "", "misissued:robot");
    if (made) made = misissue_graph_permissions(root / "pipeline");
    if (made) made = testing::make_certs(root / "pipeline", "", "hall-robot:robot:household1");
    if (made) made = testing::make_certs(root / "pipeline", "--export " + exported().string());
    made_ = new Status(made);
  }
  // A permissions mistake made on purpose: identity "misissued" keeps its robot certificate
  // (OU=robot) but gets, signed by the CA, the permissions of the graph role. Access control then
  // lets it publish graph states; only the readers' role check stands in its way.
  static Status misissue_graph_permissions(const std::filesystem::path& dir) {
    const std::filesystem::path id = dir / "misissued";
    const std::string command = fmt::format(
        "subject=$(openssl x509 -in '{0}/cert.pem' -noout -subject -nameopt RFC2253) && "
        "'{1}' permissions --identity misissued --role graph --subject \"${{subject#subject=}}\" "
        "--not-before 2020-01-01T00:00:00 --not-after 2100-01-01T00:00:00 > '{0}/graph.xml' && "
        "openssl smime -sign -text -in '{0}/graph.xml' -out '{0}/permissions.p7s' "
        "-signer '{2}/ca/ca.pem' -inkey '{2}/ca/ca.key'",
        id.string(), STREAK_SECURITY_TOOL, dir.string());
    if (std::system(("bash -c '" + escape_single_quotes(command) + "'").c_str()) == 0) {
      return ok_status();
    }
    return make_error(ErrorCode::kIo, "cannot misissue permissions: {}", command);
  }
  static std::string escape_single_quotes(const std::string& text) {
    std::string out;
    for (const char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return out;
  }

  static void TearDownTestSuite() {
    delete made_;
    delete dir_;
  }
  void SetUp() override { ASSERT_TRUE(made_->ok()) << made_->error().message; }

  static std::filesystem::path pipeline() { return dir_->path() / "pipeline"; }
  static std::filesystem::path exported() { return dir_->path() / "exported"; }

  static std::unique_ptr<dds::ServiceContext> secured(int domain, const std::string& identity) {
    auto ctx = testing::secured_context(domain, pipeline(), identity);
    EXPECT_TRUE(ctx.ok()) << (ctx.ok() ? "" : ctx.error().message);
    return ctx.ok() ? std::move(*ctx) : nullptr;
  }

  static msg::GraphState state(std::uint32_t tick) {
    msg::GraphState message;
    message.household("household0");
    message.tick(tick);
    message.seq(tick + 1);
    message.parent({1, 2, 3});
    return message;
  }

  static inline testing::TempDir* dir_ = nullptr;
  static inline Status* made_ = nullptr;
};

TEST_F(SecurityTest, PermittedPairExchangesEverySample) {
  auto graph = secured(170, "graph");
  auto predict = secured(170, "predict");
  ASSERT_TRUE(graph && predict);
  Collector<msg::GraphStatePubSubType> received(*predict, dds::topics::kGraphStates);
  auto writer = dds::Writer<msg::GraphStatePubSubType>::create(*graph, dds::topics::kGraphStates);
  ASSERT_TRUE(writer.ok()) << writer.error().message;
  ASSERT_TRUE((*writer)->wait_for_readers(1, kWait));
  for (std::uint32_t k = 0; k < kSamples; ++k) ASSERT_TRUE((*writer)->write(state(k)).ok());
  ASSERT_TRUE(wait_until([&] { return received.size() == kSamples; }, kWait));
  EXPECT_EQ(received.items().back().tick(), kSamples - 1);
}

TEST_F(SecurityTest, ExportedIdentityHoldsOnlyItsOwnKeyAndWorks) {
  std::vector<std::string> files;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(exported() / "graph")) {
    if (entry.is_regular_file()) {
      files.push_back(std::filesystem::relative(entry.path(), exported() / "graph").string());
    }
  }
  std::sort(files.begin(), files.end());
  EXPECT_EQ(files,
            (std::vector<std::string>{"ca/ca.pem", "ca/crl.pem", "governance.p7s", "graph/cert.pem",
                                      "graph/key.pem", "graph/permissions.p7s"}));

  auto graph = testing::secured_context(175, exported() / "graph", "graph");
  auto predict = testing::secured_context(175, exported() / "predict", "predict");
  ASSERT_TRUE(graph.ok()) << graph.error().message;
  ASSERT_TRUE(predict.ok()) << predict.error().message;
  Collector<msg::GraphStatePubSubType> received(**predict, dds::topics::kGraphStates);
  auto writer = dds::Writer<msg::GraphStatePubSubType>::create(**graph, dds::topics::kGraphStates);
  ASSERT_TRUE(writer.ok()) << writer.error().message;
  ASSERT_TRUE((*writer)->wait_for_readers(1, kWait));
  for (std::uint32_t k = 0; k < kSamples; ++k) ASSERT_TRUE((*writer)->write(state(k)).ok());
  EXPECT_TRUE(wait_until([&] { return received.size() == kSamples; }, kWait));
}

TEST_F(SecurityTest, RogueParticipantWithoutCertificatesGetsNothingEitherWay) {
  // The rogue is up first, so it is on the domain for the whole secured exchange.
  auto rogue = testing::loopback_context(171, "test-rogue");
  ASSERT_TRUE(rogue);
  Collector<msg::GraphStatePubSubType> rogue_received(*rogue, dds::topics::kGraphStates);
  auto rogue_writer =
      dds::Writer<msg::GraphStatePubSubType>::create(*rogue, dds::topics::kGraphStates);
  ASSERT_TRUE(rogue_writer.ok());
  for (std::uint32_t k = 0; k < kSamples; ++k) ASSERT_TRUE((*rogue_writer)->write(state(k)).ok());

  auto graph = secured(171, "graph");
  auto predict = secured(171, "predict");
  ASSERT_TRUE(graph && predict);
  Collector<msg::GraphStatePubSubType> received(*predict, dds::topics::kGraphStates);
  auto writer = dds::Writer<msg::GraphStatePubSubType>::create(*graph, dds::topics::kGraphStates);
  ASSERT_TRUE(writer.ok());
  ASSERT_TRUE((*writer)->wait_for_readers(1, kWait));
  for (std::uint32_t k = 0; k < kSamples; ++k) {
    ASSERT_TRUE((*writer)->write(state(100 + k)).ok());
    ASSERT_TRUE((*rogue_writer)->write(state(200 + k)).ok());
  }
  ASSERT_TRUE(wait_until([&] { return received.size() == kSamples; }, kWait));
  ASSERT_TRUE((*writer)->wait_for_acknowledgments(kWait));

  // The rogue's reader and writer match each other and nothing else.
  std::size_t n_rogue_got_secured = 0;
  for (const msg::GraphState& sample : rogue_received.items()) {
    n_rogue_got_secured += sample.tick() >= 100 && sample.tick() < 100 + kSamples;
  }
  EXPECT_EQ(n_rogue_got_secured, 0u);
  EXPECT_TRUE(wait_until([&] { return rogue_received.size() == 2 * kSamples; }, kWait));  // its own
  EXPECT_EQ(rogue_received.matched(), 1);
  EXPECT_EQ((*rogue_writer)->matched(), 1);
  EXPECT_EQ((*writer)->matched(), 1);  // the secured reader only
  for (const msg::GraphState& sample : received.items()) {
    EXPECT_GE(sample.tick(), 100u);
    EXPECT_LT(sample.tick(), 100u + kSamples);
  }
}

TEST_F(SecurityTest, IdentityIsRefusedAWriterItsPermissionsDoNotGrant) {
  auto echo = secured(172, "echo");
  auto train = secured(172, "train");
  auto robot = secured(172, "robot");
  ASSERT_TRUE(echo && train && robot);
  auto forged =
      dds::Writer<msg::ModelSnapshotPubSubType>::create(*echo, dds::topics::kModelSnapshots);
  ASSERT_FALSE(forged.ok());
  EXPECT_NE(forged.error().message.find("may identity echo publish it"), std::string::npos)
      << forged.error().message;
  EXPECT_FALSE(
      dds::Writer<msg::ModelSnapshotPubSubType>::create(*robot, dds::topics::kModelSnapshots).ok());
  EXPECT_FALSE(
      dds::Writer<msg::TrainingSamplePubSubType>::create(*robot, dds::topics::kSamples).ok());
  // What the table grants is granted.
  EXPECT_TRUE(
      dds::Writer<msg::ModelSnapshotPubSubType>::create(*train, dds::topics::kModelSnapshots).ok());
  EXPECT_TRUE(dds::Writer<msg::PredictionRequestPubSubType>::create(
                  *robot, dds::topics::kPredictionRequests)
                  .ok());
  auto ignore = [](msg::ModelSnapshot&&) {};
  EXPECT_TRUE(
      dds::Reader<msg::ModelSnapshotPubSubType>::create(*echo, dds::topics::kModelSnapshots, ignore)
          .ok());
  // Denied: create_datareader fails, and the half-built Reader is destroyed without a DataReader.
  EXPECT_FALSE(dds::Reader<msg::ModelSnapshotPubSubType>::create(
                   *robot, dds::topics::kModelSnapshots, ignore)
                   .ok());
}

TEST_F(SecurityTest, ReaderDropsSamplesOfAWriterWhoseCertificateRoleMayNotWriteTheTopic) {
  auto graph = secured(174, "graph");
  auto predict = secured(174, "predict");
  auto misissued = secured(174, "misissued");
  ASSERT_TRUE(graph && predict && misissued);
  Collector<msg::GraphStatePubSubType> received(*predict, dds::topics::kGraphStates);
  auto writer = dds::Writer<msg::GraphStatePubSubType>::create(*graph, dds::topics::kGraphStates);
  auto forger =
      dds::Writer<msg::GraphStatePubSubType>::create(*misissued, dds::topics::kGraphStates);
  ASSERT_TRUE(writer.ok() && forger.ok());  // access control let both in
  ASSERT_TRUE((*writer)->wait_for_readers(1, kWait));
  ASSERT_TRUE((*forger)->wait_for_readers(1, kWait));
  for (std::uint32_t k = 0; k < kSamples; ++k) {
    ASSERT_TRUE((*forger)->write(state(200 + k)).ok());
    ASSERT_TRUE((*writer)->write(state(100 + k)).ok());
  }
  ASSERT_TRUE((*forger)->wait_for_acknowledgments(kWait));  // delivered, then dropped
  ASSERT_TRUE(wait_until([&] { return received.size() == kSamples; }, kWait));
  ASSERT_TRUE((*writer)->wait_for_acknowledgments(kWait));
  EXPECT_EQ(received.size(), kSamples);
  for (const msg::GraphState& sample : received.items()) EXPECT_LT(sample.tick(), 200u);
}

// A robot whose certificate names household1 (make-certs.sh hall-robot:robot:household1): ingest
// takes its reports of household1 and drops those it sends for household0; the robot identity
// without households reports any.
TEST_F(SecurityTest, ARobotLimitedToItsHouseholdsIsReadOnlyForThem) {
  constexpr int kDomain = 199;
  auto ingest = secured(kDomain, "ingest");
  auto hall_robot = secured(kDomain, "hall-robot");
  auto robot = secured(kDomain, "robot");
  ASSERT_TRUE(ingest && hall_robot && robot);
  Collector<msg::RobotObservationPubSubType> received(*ingest, dds::topics::kRawObservations);
  auto limited = dds::Writer<msg::RobotObservationPubSubType>::create(
      *hall_robot, dds::topics::kRawObservations);
  auto unlimited =
      dds::Writer<msg::RobotObservationPubSubType>::create(*robot, dds::topics::kRawObservations);
  ASSERT_TRUE(limited.ok() && unlimited.ok());
  ASSERT_TRUE((*limited)->wait_for_readers(1, kWait) && (*unlimited)->wait_for_readers(1, kWait));
  const auto report = [](const char* household, std::uint64_t seq) {
    msg::RobotObservation message;
    message.household(household);
    message.seq(seq);
    message.stamp_s(1.7e9);
    return message;
  };
  for (std::uint64_t k = 1; k <= kSamples; ++k) {
    ASSERT_TRUE((*limited)->write(report(k % 2 == 0 ? "household1" : "household0", k)).ok());
  }
  ASSERT_TRUE((*unlimited)->write(report("household0", 100)).ok());
  ASSERT_TRUE((*limited)->wait_for_acknowledgments(kWait));  // delivered, then dropped
  ASSERT_TRUE(wait_until([&] { return received.size() == kSamples / 2 + 1; }, kWait));
  ASSERT_TRUE((*unlimited)->wait_for_acknowledgments(kWait));
  const auto items = received.items();
  ASSERT_EQ(items.size(), kSamples / 2 + 1);
  for (const msg::RobotObservation& item : items) {
    EXPECT_TRUE(item.household() == "household1" || item.seq() == 100) << item.seq();
  }
}

// A participant without certificates announcing graph's GUID prefix (from another process, as an
// attacker's would be), then leaving, makes Fast DDS 2.9 drop the authenticated graph at predict
// and discover it again, and the two never authenticate again: no sample flows. That must not be
// silent: predict names graph as a peer it cannot authenticate, and a new predict participant (what
// the PeerWatchdog's restart makes) authenticates afresh and gets every sample.
TEST_F(SecurityTest, SpoofedGuidPrefixIsNamedAndANewParticipantAuthenticatesAfresh) {
  auto graph = secured(188, "graph");
  auto predict = secured(188, "predict");
  ASSERT_TRUE(graph && predict);
  auto writer = dds::Writer<msg::GraphStatePubSubType>::create(*graph, dds::topics::kGraphStates);
  ASSERT_TRUE(writer.ok()) << writer.error().message;
  {
    Collector<msg::GraphStatePubSubType> received(*predict, dds::topics::kGraphStates);
    ASSERT_TRUE((*writer)->wait_for_readers(1, kWait));
    ASSERT_TRUE((*writer)->write(state(0)).ok());
    ASSERT_TRUE(wait_until([&] { return received.size() == 1; }, kWait));
  }

  std::ostringstream prefix;
  prefix << graph->participant()->guid().guidPrefix;
  auto spoofer = launch::ChildProcess::spawn("spoofer", {STREAK_SPOOFER, "188", prefix.str()},
                                             dir_->path() / "spoofer.log");
  ASSERT_TRUE(spoofer.ok()) << spoofer.error().message;
  // While it announces, predict ignores the identity it claims; when it leaves, Fast DDS drops
  // the prefix at predict, the genuine graph with it, and the pair never authenticates again.
  ASSERT_TRUE(wait_until(
      [&] {
        return testing::read_text(dir_->path() / "spoofer.log").find("announcing") !=
               std::string::npos;
      },
      kWait));
  EXPECT_EQ(spoofer->stop(), 0);
  const auto graph_named = [&] {
    for (const auto& peer : predict->unauthenticated_peers(std::chrono::seconds(1))) {
      if (peer.participant == prefix.str() && peer.role == dds::Role::kGraph) {
        return std::find(peer.topics.begin(), peer.topics.end(), dds::topics::kGraphStates.name) !=
               peer.topics.end();
      }
    }
    return false;
  };
  ASSERT_TRUE(wait_until(graph_named, kWait));
  // What a service does then: its watchdog gives up on the pair and stops it, naming graph.
  {
    const std::atomic<bool> never{false};
    dds::PeerWatchdog watchdog(*predict, std::chrono::seconds(2), never);
    ASSERT_TRUE(wait_until([&] { return watchdog.stop().load(); }, kWait));
    ASSERT_TRUE(watchdog.failure());
    EXPECT_NE(watchdog.failure()->message.find("graph (test-graph, " + prefix.str()),
              std::string::npos)
        << watchdog.failure()->message;
  }

  predict.reset();
  predict = secured(188, "predict");
  ASSERT_TRUE(predict);
  Collector<msg::GraphStatePubSubType> received(*predict, dds::topics::kGraphStates);
  ASSERT_TRUE(wait_until([&] { return received.matched() == 1; }, kWait));
  for (std::uint32_t k = 1; k < kSamples; ++k) ASSERT_TRUE((*writer)->write(state(k)).ok());
  // Transient local: the first sample comes again, from the writer's history.
  ASSERT_TRUE(wait_until([&] { return received.size() == kSamples; }, kWait))
      << received.size() << " of " << kSamples << " samples";
  EXPECT_EQ(received.items().back().tick(), kSamples - 1);
}

// Participants joining and leaving while a secured pair streams: a hundred without certificates
// and ten with the echo identity (each one a handshake). Every sample arrives, in order, and the
// pair has no peer left unauthenticated.
TEST_F(SecurityTest, ParticipantsJoiningAndLeavingAHundredTimesLoseNothing) {
  constexpr int kDomain = 196;
  constexpr std::uint32_t kStates = 400;
  auto graph = secured(kDomain, "graph");
  auto predict = secured(kDomain, "predict");
  ASSERT_TRUE(graph && predict);
  Collector<msg::GraphStatePubSubType> received(*predict, dds::topics::kGraphStates);
  auto writer = dds::Writer<msg::GraphStatePubSubType>::create(*graph, dds::topics::kGraphStates);
  ASSERT_TRUE(writer.ok()) << writer.error().message;
  ASSERT_TRUE((*writer)->wait_for_readers(1, kWait));
  std::atomic<bool> churned{false};
  std::thread churn([&] {
    for (int k = 0; k < 110; ++k) {
      if (k % 11 == 10) {
        auto echo = testing::secured_context(kDomain, pipeline(), "echo");
        EXPECT_TRUE(echo.ok());
      } else {
        EXPECT_TRUE(testing::loopback_context(kDomain, "test-churn"));
      }
    }
    churned = true;
  });
  std::uint32_t k = 0;
  bool written = true;
  for (; written && (k < kStates || !churned); ++k) written = (*writer)->write(state(k)).ok();
  churn.join();
  ASSERT_TRUE(written) << "state " << k - 1 << " not written";
  ASSERT_TRUE(wait_until([&] { return received.size() == k; }, kWait))
      << received.size() << " of " << k << " samples";
  const auto items = received.items();
  for (std::uint32_t i = 0; i < k; ++i) ASSERT_EQ(items[i].tick(), i);
  EXPECT_TRUE(predict->unauthenticated_peers(std::chrono::milliseconds(0)).empty());
}

TEST_F(SecurityTest, ExpiredCertificateIsRefused) {
  auto expired = testing::secured_context(173, pipeline(), "expired");
  ASSERT_FALSE(expired.ok());
  EXPECT_NE(expired.error().message.find("expired/cert.pem: the certificate has expired"),
            std::string::npos)
      << expired.error().message;
}

TEST_F(SecurityTest, CertificateOfAnotherCaIsRefused) {
  auto foreign = testing::secured_context(173, pipeline(), "foreign-graph");
  ASSERT_FALSE(foreign.ok());
  EXPECT_NE(
      foreign.error().message.find("foreign-graph/cert.pem: the certificate is not issued by"),
      std::string::npos)
      << foreign.error().message;
}

TEST_F(SecurityTest, MissingIdentityNamesTheFile) {
  auto missing = testing::secured_context(173, pipeline(), "kitchen-robot");
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.error().message.find("kitchen-robot/cert.pem: missing"), std::string::npos)
      << missing.error().message;
}

// A security folder of this test's own, for the tests that revoke or edit what is in it.
Result<std::filesystem::path> own_folder(const std::filesystem::path& root, const char* name,
                                         const std::string& identities) {
  const std::filesystem::path dir = root / name;
  if (auto made = testing::make_certs(dir, "", identities); !made) return made.error();
  return dir;
}

bool any_tick_at_least(const std::vector<msg::GraphState>& samples, std::uint32_t tick) {
  return std::any_of(samples.begin(), samples.end(),
                     [tick](const msg::GraphState& sample) { return sample.tick() >= tick; });
}

TEST_F(SecurityTest, RevokedIdentityIsRefusedAtStartNamingTheRevocationList) {
  auto dir = own_folder(dir_->path(), "revoked-at-start", "graph doomed:graph");
  ASSERT_TRUE(dir.ok()) << dir.error().message;
  const auto crl = *dir / "ca" / "crl.pem";
  // Made with the CA, empty, and valid (every other test's participants load such a list; no
  // participant is spent on it: Fast DDS 2.9 never reuses a participant id in a process, and
  // loopback discovery probes the first 32).
  ASSERT_TRUE(std::filesystem::is_regular_file(crl));
  EXPECT_TRUE(testing::command_output(
                  fmt::format("openssl verify -crl_check -CAfile '{}' -CRLfile '{}' '{}'",
                              (*dir / "ca" / "ca.pem").string(), crl.string(),
                              (*dir / "doomed" / "cert.pem").string()))
                  .ok());

  auto revoked = testing::revoke(*dir, "doomed");
  ASSERT_TRUE(revoked.ok()) << revoked.error().message;
  EXPECT_NE(revoked->find("revoked doomed"), std::string::npos) << *revoked;
  EXPECT_TRUE(testing::revoke(*dir, "doomed").ok());  // again: nothing to do, not an error

  auto doomed = testing::secured_context(191, *dir, "doomed");
  ASSERT_FALSE(doomed.ok());
  EXPECT_NE(doomed.error().message.find("doomed/cert.pem: the certificate is revoked (" +
                                        crl.string() + ")"),
            std::string::npos)
      << doomed.error().message;
  // The others of that CA still start, Fast DDS taking the list that names doomed.
  auto graph = testing::secured_context(191, *dir, "graph");
  EXPECT_TRUE(graph.ok()) << graph.error().message;
}

// Fast DDS checks the peer's certificate against its own revocation list in the handshake. graph
// is revoked after its participant exists (so our own check at start cannot stop it): echo, up
// since before, keeps it (a participant reads the list when it starts), while predict, started
// after the revocation, never authenticates it and gets only the samples of another graph
// identity.
TEST_F(SecurityTest, RevokedPeerIsNotAuthenticatedByAParticipantStartedAfterTheRevocation) {
  auto dir = own_folder(dir_->path(), "revoked-peer", "graph predict echo graph-b:graph");
  ASSERT_TRUE(dir.ok()) << dir.error().message;
  auto graph = testing::participant(189, *dir, "graph");
  auto echo = testing::participant(189, *dir, "echo");
  ASSERT_TRUE(graph && echo);
  Collector<msg::GraphStatePubSubType> at_echo(*echo, dds::topics::kGraphStates);
  auto writer = dds::Writer<msg::GraphStatePubSubType>::create(*graph, dds::topics::kGraphStates);
  ASSERT_TRUE(writer.ok()) << writer.error().message;
  ASSERT_TRUE((*writer)->wait_for_readers(1, kWait));
  ASSERT_TRUE((*writer)->write(state(100)).ok());
  ASSERT_TRUE(wait_until([&] { return at_echo.size() == 1; }, kWait));

  auto revoked = testing::revoke(*dir, "graph");
  ASSERT_TRUE(revoked.ok()) << revoked.error().message;
  EXPECT_FALSE(testing::secured_context(189, *dir, "graph").ok());  // not a second time

  auto predict = testing::participant(189, *dir, "predict");
  auto graph_b = testing::participant(189, *dir, "graph-b");
  ASSERT_TRUE(predict && graph_b);
  Collector<msg::GraphStatePubSubType> at_predict(*predict, dds::topics::kGraphStates);
  auto writer_b =
      dds::Writer<msg::GraphStatePubSubType>::create(*graph_b, dds::topics::kGraphStates);
  ASSERT_TRUE(writer_b.ok()) << writer_b.error().message;
  ASSERT_TRUE((*writer_b)->wait_for_readers(2, kWait));  // echo and predict
  for (std::uint32_t k = 0; k < kSamples; ++k) {
    ASSERT_TRUE((*writer_b)->write(state(k)).ok());
    ASSERT_TRUE((*writer)->write(state(101 + k)).ok());
  }
  ASSERT_TRUE(wait_until([&] { return at_predict.size() >= kSamples; }, kWait));
  ASSERT_TRUE(wait_until([&] { return at_echo.size() == 1 + 2 * kSamples; }, kWait))
      << at_echo.size();  // graph's samples went out, to the peer that authenticated it

  // graph's history is transient local: had predict authenticated it, all of it would come.
  EXPECT_FALSE(wait_until(
      [&] { return any_tick_at_least(at_predict.items(), 100) || (*writer)->matched() > 1; },
      std::chrono::seconds(5)));
  EXPECT_EQ(at_predict.size(), kSamples);
  EXPECT_EQ((*writer)->matched(), 1);  // echo's reader only
}

TEST_F(SecurityTest, KeysAndTheCaFolderAreTheOwnersOnly) {
  EXPECT_EQ(testing::mode_of(pipeline() / "ca"), 0700u);
  EXPECT_EQ(testing::mode_of(pipeline() / "ca" / "ca.key"), 0600u);
  for (const char* name :
       {"ingest", "graph", "buffer", "train", "predict", "echo", "robot", "expired", "misissued"}) {
    SCOPED_TRACE(name);
    EXPECT_EQ(testing::mode_of(pipeline() / name / "key.pem"), 0600u);
    EXPECT_EQ(testing::mode_of(pipeline() / name), 0700u);  // the umask, not only the key
  }
  for (const char* name : {"ingest", "graph", "buffer", "train", "predict", "echo", "robot"}) {
    SCOPED_TRACE(name);
    EXPECT_EQ(testing::mode_of(exported() / name / name / "key.pem"), 0600u);
  }
}

TEST_F(SecurityTest, IdentityCertificatesLast90DaysByDefaultAndTheCa3650) {
  EXPECT_EQ(testing::lifetime_days(pipeline() / "graph" / "cert.pem"), 90);
  EXPECT_EQ(testing::lifetime_days(pipeline() / "ca" / "ca.pem"), 3650);
  // notAfter is 90 days from now (openssl x509 -checkend: 0 when it is still valid then).
  const std::string cert = (pipeline() / "graph" / "cert.pem").string();
  EXPECT_TRUE(testing::command_output(
                  fmt::format("openssl x509 -in '{}' -noout -checkend {}", cert, 89 * 86400))
                  .ok());
  EXPECT_FALSE(testing::command_output(
                   fmt::format("openssl x509 -in '{}' -noout -checkend {}", cert, 91 * 86400))
                   .ok());
  const auto week = dir_->path() / "week";
  ASSERT_TRUE(testing::make_certs(week, "--days 7", "echo").ok());
  EXPECT_EQ(testing::lifetime_days(week / "echo" / "cert.pem"), 7);
}

// What streak-security generates for an identity changed (here: its stored permissions.xml and
// .p7s lost the graph states, as if made from an older topic table): a second run of
// make-certs.sh says so, writes and signs the table's permissions again, and the writer the
// stale ones refused is granted. Same for the governance. A third run has nothing to do.
TEST_F(SecurityTest, ChangedPermissionsAndGovernanceAreRegeneratedByTheNextRun) {
  auto dir = own_folder(dir_->path(), "regenerated", "graph");
  ASSERT_TRUE(dir.ok()) << dir.error().message;
  const auto xml = *dir / "graph" / "permissions.xml";
  const std::string fresh = testing::read_text(xml);
  const std::string topic = fmt::format("<topic>{}</topic>", dds::topics::kGraphStates.name);
  std::string stale = fresh;
  const auto at = stale.find(topic);
  ASSERT_NE(at, std::string::npos);
  stale.erase(at, topic.size());
  testing::write_text(xml, stale);
  ASSERT_TRUE(testing::sign_with_ca(*dir, xml, *dir / "graph" / "permissions.p7s").ok());
  const auto governance = *dir / "governance.xml";
  std::string old_governance = testing::read_text(governance);
  const auto none = old_governance.find("<rtps_protection_kind>NONE");
  ASSERT_NE(none, std::string::npos);
  old_governance.replace(none, std::char_traits<char>::length("<rtps_protection_kind>NONE"),
                         "<rtps_protection_kind>SIGN");
  testing::write_text(governance, old_governance);
  {
    auto graph = testing::participant(192, *dir, "graph");
    ASSERT_TRUE(graph);
    EXPECT_FALSE(
        dds::Writer<msg::GraphStatePubSubType>::create(*graph, dds::topics::kGraphStates).ok());
  }

  auto rerun = testing::run_make_certs(fmt::format("'{}' graph", dir->string()));
  ASSERT_TRUE(rerun.ok()) << rerun.error().message;
  EXPECT_NE(rerun->find("regenerated the permissions of graph"), std::string::npos) << *rerun;
  EXPECT_NE(rerun->find("regenerated the governance"), std::string::npos) << *rerun;
  EXPECT_EQ(testing::read_text(xml), fresh);
  EXPECT_NE(testing::read_text(governance).find("<rtps_protection_kind>NONE"), std::string::npos);
  {
    auto graph = testing::participant(192, *dir, "graph");
    ASSERT_TRUE(graph);
    auto writer = dds::Writer<msg::GraphStatePubSubType>::create(*graph, dds::topics::kGraphStates);
    EXPECT_TRUE(writer.ok()) << writer.error().message;
  }

  auto again = testing::run_make_certs(fmt::format("'{}' graph", dir->string()));
  ASSERT_TRUE(again.ok()) << again.error().message;
  EXPECT_EQ(again->find("regenerated"), std::string::npos) << *again;
}

}  // namespace
}  // namespace streak
