// SPDX-License-Identifier: Apache-2.0
// streak-security: prints the DDS Security governance or one identity's permissions as XML, for
// deploy/security/make-certs.sh to sign. The permissions come from the topic table.
#include <iostream>

#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include "security_documents.hpp"
#include "streak/dds/service_main.hpp"

int main(int argc, char** argv) {
  spdlog::set_default_logger(spdlog::stderr_color_mt("streak-security"));  // stdout: the XML
  CLI::App app{"Prints the DDS Security governance or an identity's permissions (XML to sign).",
               "streak-security"};
  app.require_subcommand(1);
  std::string log_level = "info";
  streak::cli::add_log_level_option(app, log_level);
  auto* governance = app.add_subcommand("governance", "the domain rules of the pipeline");
  std::string rtps_protection = "NONE";
  governance
      ->add_option("--rtps-protection", rtps_protection,
                   "rtps_protection_kind: NONE, or SIGN (every RTPS message signed; Fast DDS 2.9.1 "
                   "aborts with it when participants join and leave, see the README)")
      ->capture_default_str();
  auto* permissions = app.add_subcommand(
      "permissions", "what one identity may publish and subscribe, from the topic table");
  streak::security::Grant grant;
  std::string role;
  permissions->add_option("--identity", grant.identity, "identity name, e.g. kitchen-robot")
      ->required();
  permissions->add_option("--role", role, "ingest, graph, buffer, train, predict, echo or robot")
      ->required();
  permissions->add_option("--subject", grant.subject, "certificate subject, RFC 2253")->required();
  permissions->add_option("--not-before", grant.not_before, "UTC YYYY-MM-DDTHH:MM:SS")->required();
  permissions->add_option("--not-after", grant.not_after, "UTC YYYY-MM-DDTHH:MM:SS")->required();
  std::string naming = "plain";
  streak::dds::add_naming_option(*permissions, naming);
  return streak::dds::run_main(app, argc, argv, [&]() -> streak::Status {
    if (auto applied = streak::cli::apply_log_level(log_level); !applied) return applied;
    if (governance->parsed()) {
      auto protection = streak::security::parse_rtps_protection(rtps_protection);
      if (!protection) return protection.error();
      std::cout << streak::security::governance_xml(*protection);
      return streak::ok_status();
    }
    auto parsed = streak::dds::parse_role(role);
    if (!parsed) return parsed.error();
    grant.role = *parsed;
    auto names = streak::dds::parse_naming(naming);
    if (!names) return names.error();
    grant.naming = *names;
    auto xml = streak::security::permissions_xml(grant);
    if (!xml) return xml.error();
    std::cout << *xml;
    return streak::ok_status();
  });
}
