// SPDX-License-Identifier: Apache-2.0
// test-spoofer: a participant without certificates that announces another participant's GUID
// prefix (Fast DDS lets a participant choose its own: wire_protocol().prefix), over loopback,
// its announcements numbered past the genuine one's, until SIGTERM. Its own process, as an
// attacker's would be: in the test's process Fast DDS would deliver the prefix's traffic to the
// genuine participant there.
//   test-spoofer DOMAIN PREFIX      (PREFIX as Fast DDS prints it: 12 hex bytes joined by '.')
//   test-spoofer DOMAIN name:NAME   (the prefix of the first participant named NAME it discovers:
//                                    what an attacker on the network reads from discovery)
#include <atomic>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <mutex>
#include <optional>
#include <sstream>
#include <string>
#include <thread>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>

namespace {

namespace fdds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastrtps::rtps;

volatile std::sig_atomic_t g_stop = 0;
extern "C" void on_stop(int /*signal*/) { g_stop = 1; }

// Participant QoS over 127.0.0.1 only, announcing every 200 ms.
fdds::DomainParticipantQos loopback_qos(const char* name) {
  fdds::DomainParticipantQos qos =
      fdds::DomainParticipantFactory::get_instance()->get_default_participant_qos();
  qos.name(name);
  qos.wire_protocol().builtin.discovery_config.leaseDuration_announcementperiod =
      eprosima::fastrtps::Duration_t(0, 200'000'000);
  qos.transport().use_builtin_transports = false;
  auto udp = std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>();
  udp->interfaceWhiteList.emplace_back("127.0.0.1");
  udp->maxInitialPeersRange = 32;
  qos.transport().user_transports.push_back(udp);
  rtps::Locator_t peer;
  rtps::IPLocator::setIPv4(peer, 127, 0, 0, 1);
  qos.wire_protocol().builtin.initialPeersList.push_back(peer);
  return qos;
}

// Remembers the prefix of the first participant discovered under a name.
class NameFinder final : public fdds::DomainParticipantListener {
 public:
  explicit NameFinder(std::string name) : name_(std::move(name)) {}
  void on_participant_discovery(fdds::DomainParticipant* /*self*/,
                                rtps::ParticipantDiscoveryInfo&& info) override {
    if (info.status != rtps::ParticipantDiscoveryInfo::DISCOVERED_PARTICIPANT ||
        info.info.m_participantName.to_string() != name_) {
      return;
    }
    std::lock_guard lock(mutex_);
    if (!found_) found_ = info.info.m_guid.guidPrefix;
  }
  std::optional<rtps::GuidPrefix_t> found() const {
    std::lock_guard lock(mutex_);
    return found_;
  }

 private:
  std::string name_;
  mutable std::mutex mutex_;
  std::optional<rtps::GuidPrefix_t> found_;
};

// The prefix of the first participant named `name` on the domain; empty if stopped first.
std::optional<rtps::GuidPrefix_t> discover(int domain, const std::string& name) {
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  NameFinder finder(name);
  fdds::DomainParticipant* participant = factory->create_participant(
      domain, loopback_qos("test-spoofer-finder"), &finder, fdds::StatusMask::none());
  if (participant == nullptr) return std::nullopt;
  std::optional<rtps::GuidPrefix_t> prefix;
  while (g_stop == 0 && !(prefix = finder.found())) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  factory->delete_participant(participant);
  return prefix;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: test-spoofer DOMAIN PREFIX|name:NAME\n");
    return 2;
  }
  std::signal(SIGTERM, on_stop);
  std::signal(SIGINT, on_stop);
  const int domain = std::atoi(argv[1]);
  const std::string target = argv[2];
  rtps::GuidPrefix_t prefix;
  if (target.rfind("name:", 0) == 0) {
    const auto found = discover(domain, target.substr(5));
    if (!found) return 0;  // stopped before the victim appeared
    prefix = *found;
  } else {
    std::istringstream(target) >> prefix;
  }
  if (prefix == rtps::GuidPrefix_t::unknown()) {
    std::fprintf(stderr, "test-spoofer: '%s' is not a GUID prefix\n", argv[2]);
    return 2;
  }
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  fdds::DomainParticipantQos qos = loopback_qos("test-spoofer");
  qos.wire_protocol().prefix = prefix;
  fdds::DomainParticipant* participant = factory->create_participant(domain, qos);
  if (participant == nullptr) {
    std::fprintf(stderr, "test-spoofer: cannot create the participant\n");
    return 1;
  }
  // A reader takes a participant's announcement only if its sequence number is above the last
  // it had from that prefix: each change of the user data is a new announcement, one number up.
  // The participant's own QoS: Fast DDS filled in what creation decided (immutable from then on).
  fdds::DomainParticipantQos announced = participant->get_qos();
  for (unsigned char round = 1; round <= 64; ++round) {
    announced.user_data().data_vec({round});
    if (const ReturnCode_t changed = participant->set_qos(announced);
        changed != ReturnCode_t::RETCODE_OK) {
      std::fprintf(stderr, "test-spoofer: cannot change its user data (return code %d)\n",
                   static_cast<int>(changed()));
      return 1;
    }
  }
  std::ostringstream text;
  text << prefix;
  std::printf("test-spoofer: announcing %s\n", text.str().c_str());
  std::fflush(stdout);
  while (g_stop == 0) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  factory->delete_participant(participant);
  return 0;
}
