// SPDX-License-Identifier: Apache-2.0
// Common service options, signal handling and the main wrapper.
#include "streak/dds/service_main.hpp"

#include <csignal>
#include <cstdlib>
#include <exception>

#include <fastdds/dds/log/Log.hpp>
#include <spdlog/spdlog.h>

namespace streak::dds {
namespace {

std::atomic<bool> g_stop{false};

extern "C" void on_stop_signal(int /*signal*/) { g_stop.store(true); }

std::string env_or(const char* name, const std::string& fallback) {
  const char* value = std::getenv(name);
  return value != nullptr && *value != '\0' ? value : fallback;
}

constexpr const char* kNamingHelp =
    "topic and type names on the wire: plain (streak/graph/state, streak::msg::GraphState) or "
    "ros2 (rt/streak/graph/state, streak_msgs::msg::dds_::GraphState_, what a ROS 2 node with "
    "ros2/streak_msgs uses); every participant of a pipeline needs the same (env STREAK_NAMING)";

}  // namespace

void add_naming_option(CLI::App& app, std::string& naming) {
  naming = env_or("STREAK_NAMING", naming);
  app.add_option("--naming", naming, kNamingHelp)
      ->capture_default_str()
      ->check(CLI::IsMember({"plain", "ros2"}));
}

void add_reader_wait_options(CLI::App& app, ReaderWait& wait, const std::string& flag_name,
                             const std::string& what) {
  app.add_option("--wait-" + flag_name, wait.n_readers, what)->capture_default_str();
  app.add_option("--wait-timeout", wait.timeout_s, "seconds to wait for those readers")
      ->capture_default_str();
}

void add_common_options(CLI::App& app, CommonOptions& options, const std::string& service_name,
                        const std::string& identity) {
  options.dds.participant_name = "streak-" + service_name;
  options.dds.security.dir = env_or("STREAK_SECURITY", "");
  options.dds.security.identity =
      env_or("STREAK_IDENTITY", identity.empty() ? service_name : identity);
  options.transport = env_or("STREAK_TRANSPORT", options.transport);
  options.peers = env_or("STREAK_PEERS", "");
  options.dds.discovery_server = env_or("STREAK_DISCOVERY_SERVER", "");
  auto* group = app.add_option_group("DDS", "Fast DDS settings");
  // CLI11 reads the environment variable through the same conversion and range check as the
  // flag: a bad STREAK_DOMAIN_ID is a usage error, never domain 0.
  group->add_option("--domain", options.dds.domain_id, "DDS domain id (env STREAK_DOMAIN_ID)")
      ->envname("STREAK_DOMAIN_ID")
      ->capture_default_str()
      ->check(CLI::Range(0, 232));
  group
      ->add_option("--transport", options.transport,
                   "default (builtin or XML profile), loopback (127.0.0.1 only), shm "
                   "(shared memory + loopback), udp (UDPv4 on every interface, no shared "
                   "memory: other hosts) (env STREAK_TRANSPORT)")
      ->capture_default_str();
  add_naming_option(*group, options.naming);
  group->add_option("--peers", options.peers,
                    "comma-separated host[:port] to discover by unicast, added to the initial "
                    "peers; no port: the first participants' ports on that host (env "
                    "STREAK_PEERS)");
  group->add_option("--discovery-server", options.dds.discovery_server,
                    "host[:port] (port 11811) of a Fast DDS Discovery Server started with "
                    "`fast-discovery-server -i 0`: discover through it as its client; not with "
                    "--security (env STREAK_DISCOVERY_SERVER; Fast DDS itself also reads "
                    "ROS_DISCOVERY_SERVER)");
  group->add_option("--profile", options.dds.profile_file,
                    "Fast DDS XML profiles file (also FASTRTPS_DEFAULT_PROFILES_FILE)");
  group->add_option("--participant-profile", options.dds.participant_profile,
                    "participant profile name inside --profile");
  group->add_option("--security", options.dds.security.dir,
                    "DDS Security folder made by deploy/security/make-certs.sh; empty: "
                    "unsecured (env STREAK_SECURITY)");
  group
      ->add_option("--identity", options.dds.security.identity,
                   "identity folder inside --security (env STREAK_IDENTITY)")
      ->capture_default_str();
  group
      ->add_option("--peer-timeout", options.peer_timeout_s,
                   "with --security: seconds a peer may stay unauthenticated before this "
                   "service stops with an error, so that its supervisor starts it afresh (Fast "
                   "DDS 2.9 does not retry a stalled handshake); 0: never (env "
                   "STREAK_PEER_TIMEOUT)")
      ->capture_default_str()
      ->envname("STREAK_PEER_TIMEOUT")
      ->check(CLI::NonNegativeNumber);
  cli::add_log_level_option(app, options.log_level, " (with Fast DDS's warnings)");
}

Status apply_common_options(CommonOptions& options) {
  auto transport = parse_transport(options.transport);
  if (!transport) return transport.error();
  options.dds.transport = *transport;
  auto naming = parse_naming(options.naming);
  if (!naming) return naming.error();
  options.dds.naming = *naming;
  options.dds.peers = split_list(options.peers);
  if (Status applied = cli::apply_log_level(options.log_level); !applied) return applied;
  const spdlog::level::level_enum level = spdlog::get_level();
  // Fast DDS's own warnings (discovery, security handshakes) at debug and trace; errors always.
  eprosima::fastdds::dds::Log::SetVerbosity(level <= spdlog::level::debug
                                                ? eprosima::fastdds::dds::Log::Warning
                                                : eprosima::fastdds::dds::Log::Error);
  return ok_status();
}

const std::atomic<bool>& stop_requested() {
  static const bool installed = [] {
    std::signal(SIGINT, on_stop_signal);
    std::signal(SIGTERM, on_stop_signal);
    return true;
  }();
  (void)installed;
  return g_stop;
}

}  // namespace streak::dds
