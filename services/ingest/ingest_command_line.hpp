// SPDX-License-Identifier: Apache-2.0
// streak-ingest's command line, in the service's library so that a test parses the launcher's
// argv with it: every IngestConfig field (dataset and live mode), and the DDS options every
// service takes.
#pragma once

#include <string>

#include <CLI/CLI.hpp>

#include "ingest_service.hpp"
#include "streak/dds/service_main.hpp"

namespace streak::services {

struct IngestCommandLine {
  dds::CommonOptions common;
  IngestConfig config;
  std::string form = "auto";
  std::string day_start;  // HH:MM, into config.live_options.day_start_min
};

// Adds every option to app, writing into line (which must outlive the parse).
void add_ingest_options(CLI::App& app, IngestCommandLine& line);
// The service's config after the parse; kConfig when the options do not make one.
Result<IngestConfig> ingest_config(const IngestCommandLine& line);

}  // namespace streak::services
