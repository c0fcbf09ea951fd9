// SPDX-License-Identifier: Apache-2.0
// streak-predict's command line, in the service's library so that a test parses the launcher's argv
// with it: every PredictConfig field, and the DDS options every service takes.
#pragma once

#include <string>

#include <CLI/CLI.hpp>

#include "predict_service.hpp"
#include "streak/dds/service_main.hpp"

namespace streak::services {

struct PredictCommandLine {
  dds::CommonOptions common;
  PredictConfig config;
};

// Adds every option to app, writing into line (which must outlive the parse).
void add_predict_options(CLI::App& app, PredictCommandLine& line);
// The service's config after the parse; kConfig when the options do not make one.
Result<PredictConfig> predict_config(const PredictCommandLine& line);

}  // namespace streak::services
