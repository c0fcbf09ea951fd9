// SPDX-License-Identifier: Apache-2.0
// streak-cyclone-client: reads the pipeline's graph states and predictions and asks for one
// prediction over Cyclone DDS (see cyclone_client.hpp); exit codes as the services' (0 ok, 1
// runtime error or timeout, 2 usage). Transport: Cyclone's own configuration, CYCLONEDDS_URI.
#include <iostream>

#include <CLI/CLI.hpp>

#include "cyclone_client.hpp"

int main(int argc, char** argv) {
  CLI::App app{
      "Reads STREAK's graph states and predictions and asks for a prediction, over "
      "Eclipse Cyclone DDS (transport from CYCLONEDDS_URI).",
      "streak-cyclone-client"};
  streak::cyclone::ClientOptions options;
  std::string naming = "plain";
  app.add_option("--domain", options.domain_id, "DDS domain id (env STREAK_DOMAIN_ID)")
      ->envname("STREAK_DOMAIN_ID")
      ->capture_default_str()
      ->check(CLI::Range(0, 232));
  app.add_option("--naming", naming, "the services' naming: plain or ros2 (env STREAK_NAMING)")
      ->envname("STREAK_NAMING")
      ->capture_default_str()
      ->check(CLI::IsMember({"plain", "ros2"}));
  app.add_option("--household", options.household, "household to ask about (default: first seen)");
  app.add_option("--request-id", options.request_id, "id of the request (1 or more)")
      ->capture_default_str();
  app.add_option("--steps", options.n_steps, "rollout steps of the request, 1..12")
      ->capture_default_str();
  app.add_option("--after-model", options.request_after_model,
                 "send the request once a tick prediction of this model version came (0: at once)")
      ->capture_default_str();
  app.add_option("--states", options.n_states, "graph states to receive at least")
      ->capture_default_str();
  app.add_option("--predictions", options.n_predictions, "tick predictions to receive at least")
      ->capture_default_str();
  app.add_option("--relocations", options.n_relocations,
                 "relocations in the tick predictions to receive at least")
      ->capture_default_str();
  app.add_option("--timeout", options.timeout_s, "seconds for all of it")->capture_default_str();
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  options.naming = naming == "ros2" ? streak::dds::Naming::kRos2 : streak::dds::Naming::kPlain;
  std::cout << std::unitbuf;  // each line as it happens, also into a file (the tests watch it)
  const auto report = streak::cyclone::run_client(options, std::cout);
  if (!report) {
    std::cerr << report.error().message << '\n';
    return report.error().code == streak::ErrorCode::kConfig ? 2 : 1;
  }
  return 0;
}
