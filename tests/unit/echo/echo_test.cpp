// SPDX-License-Identifier: Apache-2.0
// streak-echo's reader path in one process over loopback (domains 156-158): a published sample
// comes out as one JSON line equal to its to_json, a late echo of a TRANSIENT_LOCAL topic prints
// the kept history, --timeout ends a silent echo, an unknown topic is a config error, and --list
// names every topic.
#include "echo.hpp"

#include <algorithm>
#include <sstream>
#include <thread>

#include <gtest/gtest.h>

#include "dds_test_support.hpp"
#include "message_json.hpp"
#include "streak/dds/writer.hpp"
#include "topic_table.hpp"

namespace streak::echo {
namespace {

std::vector<nlohmann::json> lines_of(const std::string& text) {
  std::vector<nlohmann::json> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(nlohmann::json::parse(line));
  return lines;
}

TEST(EchoTest, PublishedSampleIsPrintedAsOneJsonLine) {
  auto echo_ctx = testing::loopback_context(156, "test-echo");
  auto probe_ctx = testing::loopback_context(156, "test-probe");
  ASSERT_TRUE(echo_ctx && probe_ctx);
  auto writer = dds::Writer<msg::RelocationPredictionPubSubType>::create(*probe_ctx,
                                                                         dds::topics::kPredictions);
  ASSERT_TRUE(writer.ok());

  std::ostringstream out;
  std::atomic<bool> stop{false};
  Result<std::uint64_t> n_lines = std::uint64_t{0};
  std::atomic<bool> echoed{false};
  std::thread sut([&] {
    n_lines = run_echo(*echo_ctx, {"streak/predict/relocations", 1, 30.0}, out, stop);
    echoed = true;
  });
  ASSERT_TRUE((*writer)->wait_for_readers(1, std::chrono::seconds(30)));
  msg::RelocationPrediction prediction;
  prediction.household("household0");
  prediction.tick(12);
  prediction.model_version(2);
  msg::ObjectRelocation move;
  move.node(5);
  move.to_node(3);
  move.probability(0.5F);
  prediction.relocations({move});
  // The echo's reader is inside run_echo; the topic is volatile and in-process delivery drops a
  // sample the reader's side has not matched yet, so publish until the echo printed its line.
  while (!echoed && (*writer)->write(prediction).ok()) {
    testing::wait_until([&] { return echoed.load(); }, std::chrono::milliseconds(200));
  }
  sut.join();

  ASSERT_TRUE(n_lines.ok());
  EXPECT_EQ(*n_lines, 1u);
  const auto lines = lines_of(out.str());
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_EQ(lines[0], to_json(prediction));
}

TEST(EchoTest, LateEchoOfADurableTopicPrintsItsHistory) {
  auto probe_ctx = testing::loopback_context(157, "test-probe");
  ASSERT_TRUE(probe_ctx);
  auto writer = dds::Writer<msg::RejectPubSubType>::create(*probe_ctx, dds::topics::kRejects);
  ASSERT_TRUE(writer.ok());
  for (std::uint64_t n = 1; n <= 2; ++n) {
    msg::Reject reject;
    reject.service("predict");
    reject.reason("reason " + std::to_string(n));
    reject.n_rejected(n);
    ASSERT_TRUE((*writer)->write(reject).ok());
  }
  auto echo_ctx = testing::loopback_context(157, "test-echo");
  ASSERT_TRUE(echo_ctx);
  std::ostringstream out;
  const std::atomic<bool> stop{false};
  auto sut = run_echo(*echo_ctx, {"streak/rejects", 2, 30.0}, out, stop);
  ASSERT_TRUE(sut.ok()) << sut.error().message;
  const auto lines = lines_of(out.str());
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines[0]["reason"], "reason 1");
  EXPECT_EQ(lines[1]["reason"], "reason 2");
  EXPECT_EQ(lines[1]["n_rejected"], 2);
}

TEST(EchoTest, TimeoutEndsASilentEchoAndUnknownTopicsAreConfigErrors) {
  auto echo_ctx = testing::loopback_context(158, "test-echo");
  ASSERT_TRUE(echo_ctx);
  std::ostringstream out;
  const std::atomic<bool> stop{false};
  auto silent = run_echo(*echo_ctx, {"streak/train/progress", 0, 0.2}, out, stop);
  ASSERT_TRUE(silent.ok());
  EXPECT_EQ(*silent, 0u);
  EXPECT_TRUE(out.str().empty());

  auto unknown = run_echo(*echo_ctx, {"streak/nope", 0, 1.0}, out, stop);
  ASSERT_FALSE(unknown.ok());
  EXPECT_EQ(unknown.error().code, ErrorCode::kConfig);
}

TEST(EchoTest, ListNamesEveryTopicWithTypeAndQos) {
  std::ostringstream out;
  list_topics(out);
  const std::string text = out.str();
  EXPECT_NE(text.find("streak/predict/relocations"), std::string::npos);
  EXPECT_NE(text.find("streak::msg::RelocationPrediction"), std::string::npos);
  EXPECT_NE(text.find("TRANSIENT_LOCAL, KEEP_LAST 8"), std::string::npos);
  EXPECT_EQ(static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n')),
            echo_topics().size());
}

}  // namespace
}  // namespace streak::echo
