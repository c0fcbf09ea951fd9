// SPDX-License-Identifier: Apache-2.0
// The core of streak-echo, apart from its main so tests can drive it: subscribe to one topic of
// the table and write every sample as one JSON line to an ostream until a count, a timeout or a
// stop flag ends it; and the --list output.
#pragma once

#include <atomic>
#include <cstdint>
#include <ostream>
#include <string>

#include "streak/core/result.hpp"
#include "streak/dds/context.hpp"

namespace streak::echo {

struct EchoOptions {
  std::string topic;        // a name of echo_topics()
  std::uint64_t count = 0;  // return after this many samples; 0: no limit
  double timeout_s = 0.0;   // return after this many seconds; 0: no limit
};

// Subscribes to options.topic on ctx (with the topic's QoS) and writes each sample as one JSON
// line to out (flushed per line), from the calling thread. Returns the number of lines written
// when count samples were written, timeout_s passed or stop was set; kConfig for an unknown
// topic or a negative timeout, kDds if the reader cannot be created.
Result<std::uint64_t> run_echo(dds::ServiceContext& ctx, const EchoOptions& options,
                               std::ostream& out, const std::atomic<bool>& stop);

// One line per topic: name, type, QoS profile name and its description, summary.
void list_topics(std::ostream& out);

}  // namespace streak::echo
