// SPDX-License-Identifier: Apache-2.0
// streak-echo's core (see echo.hpp). Samples arrive on Fast DDS listener threads; they are
// serialised there and queued, and only the calling thread writes to the stream.
#include "echo.hpp"

#include <chrono>

#include <fmt/format.h>

#include "streak/dds/inbox.hpp"
#include "topic_table.hpp"

namespace streak::echo {

Result<std::uint64_t> run_echo(dds::ServiceContext& ctx, const EchoOptions& options,
                               std::ostream& out, const std::atomic<bool>& stop) {
  const EchoTopic* topic = find_echo_topic(options.topic);
  if (topic == nullptr) {
    return make_error(ErrorCode::kConfig, "unknown topic '{}' (--list names them)", options.topic);
  }
  if (options.timeout_s < 0.0) return make_error(ErrorCode::kConfig, "--timeout must be >= 0");
  dds::Inbox<std::string> lines;
  auto subscription =
      topic->subscribe(ctx, [&lines](nlohmann::json&& sample) { lines.push(sample.dump()); });
  if (!subscription) return subscription.error();

  const auto started = std::chrono::steady_clock::now();
  const auto limit = std::chrono::duration_cast<std::chrono::steady_clock::duration>(
      std::chrono::duration<double>(options.timeout_s));
  std::uint64_t n_written = 0;
  while (!stop && (options.count == 0 || n_written < options.count)) {
    if (options.timeout_s > 0.0 && std::chrono::steady_clock::now() - started >= limit) break;
    auto line = lines.pop(std::chrono::milliseconds(50));
    if (!line) continue;
    out << *line << '\n';
    out.flush();
    ++n_written;
  }
  lines.close();  // a listener waiting for room must not hold up the subscription's removal
  return n_written;
}

void list_topics(std::ostream& out) {
  for (const EchoTopic& topic : echo_topics()) {
    out << fmt::format("{:<28} {:<36} {:<14} {} | {}\n", topic.name, topic.type_name,
                       profile_name(topic.qos), dds::describe(topic.qos), topic.summary);
  }
}

}  // namespace streak::echo
