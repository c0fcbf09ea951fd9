// SPDX-License-Identifier: Apache-2.0
// test-spoofer: a participant without certificates that announces another participant's GUID
// prefix (Fast DDS lets a participant choose its own: wire_protocol().prefix), over loopback,
// its announcements numbered past the genuine one's, until SIGTERM. Its own process, as an
// attacker's would be: in the test's process Fast DDS would deliver the prefix's traffic to the
// genuine participant there.
//   test-spoofer DOMAIN PREFIX   (PREFIX as Fast DDS prints it: 12 hex bytes joined by '.')
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <thread>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>

namespace {

volatile std::sig_atomic_t g_stop = 0;
extern "C" void on_stop(int /*signal*/) { g_stop = 1; }

}  // namespace

int main(int argc, char** argv) {
  namespace fdds = eprosima::fastdds::dds;
  namespace rtps = eprosima::fastrtps::rtps;
  if (argc != 3) {
    std::fprintf(stderr, "usage: test-spoofer DOMAIN PREFIX\n");
    return 2;
  }
  rtps::GuidPrefix_t prefix;
  std::istringstream(argv[2]) >> prefix;
  if (prefix == rtps::GuidPrefix_t::unknown()) {
    std::fprintf(stderr, "test-spoofer: '%s' is not a GUID prefix\n", argv[2]);
    return 2;
  }
  std::signal(SIGTERM, on_stop);
  std::signal(SIGINT, on_stop);
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  fdds::DomainParticipantQos qos = factory->get_default_participant_qos();
  qos.name("test-spoofer");
  qos.wire_protocol().prefix = prefix;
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
  fdds::DomainParticipant* participant = factory->create_participant(std::atoi(argv[1]), qos);
  if (participant == nullptr) {
    std::fprintf(stderr, "test-spoofer: cannot create the participant\n");
    return 1;
  }
  // A reader takes a participant's announcement only if its sequence number is above the last
  // it had from that prefix: each change of the user data is a new announcement, one number up.
  for (unsigned char round = 1; round <= 64; ++round) {
    qos.user_data().data_vec({round});
    if (participant->set_qos(qos) != ReturnCode_t::RETCODE_OK) {
      std::fprintf(stderr, "test-spoofer: cannot change its user data\n");
      return 1;
    }
  }
  std::printf("test-spoofer: announcing %s\n", argv[2]);
  std::fflush(stdout);
  while (g_stop == 0) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  factory->delete_participant(participant);
  return 0;
}
