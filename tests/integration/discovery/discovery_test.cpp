// SPDX-License-Identifier: Apache-2.0
// Peers and Discovery Server from the command line (--peers, --discovery-server): the lists and
// addresses parse or are refused with the reason, a name that does not resolve yet is left out of
// the initial peers (compose starts containers one by one), a secured participant is refused a
// Discovery Server, and two clients of a Discovery Server in this process (127.0.0.1, domain 180)
// match and exchange a sample through it.
#include <algorithm>

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/rtps/attributes/ServerAttributes.h>
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>

#include "dds_test_support.hpp"
#include "streak/dds/writer.hpp"
#include "streak/msg/statusPubSubTypes.h"

namespace streak {
namespace {

namespace fdds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastrtps::rtps;
using testing::wait_until;

constexpr int kDomain = 180;
constexpr std::uint16_t kServerPort = 47180;

TEST(SplitList, TrimsAndDropsEmptyEntries) {
  EXPECT_EQ(dds::split_list(" 10.77.0.1, 10.77.0.2:7412,,predict "),
            (std::vector<std::string>{"10.77.0.1", "10.77.0.2:7412", "predict"}));
  EXPECT_TRUE(dds::split_list("").empty());
  EXPECT_TRUE(dds::split_list(" , ").empty());
}

TEST(UdpLocator, AddressWithAndWithoutPort) {
  auto with_port = dds::udp_locator("10.77.0.2:7412");
  ASSERT_TRUE(with_port.ok()) << with_port.error().message;
  EXPECT_EQ(rtps::IPLocator::ip_to_string(*with_port), "10.77.0.2");
  EXPECT_EQ(with_port->port, 7412u);
  EXPECT_EQ(with_port->kind, LOCATOR_KIND_UDPv4);
  auto without_port = dds::udp_locator("10.77.0.3");
  ASSERT_TRUE(without_port.ok()) << without_port.error().message;
  EXPECT_EQ(without_port->port, 0u);  // Fast DDS probes the well-known ports
}

TEST(UdpLocator, NameResolvesToItsAddress) {
  auto localhost = dds::udp_locator("localhost:11811");
  ASSERT_TRUE(localhost.ok()) << localhost.error().message;
  EXPECT_EQ(rtps::IPLocator::ip_to_string(*localhost), "127.0.0.1");
}

TEST(UdpLocator, BadPortsAndEmptyHostAreRefusedWithTheReason) {
  for (const char* bad : {"10.77.0.1:0", "10.77.0.1:65536", "10.77.0.1:74x", "10.77.0.1:"}) {
    SCOPED_TRACE(bad);
    auto locator = dds::udp_locator(bad);
    ASSERT_FALSE(locator.ok());
    EXPECT_NE(locator.error().message.find("1..65535"), std::string::npos)
        << locator.error().message;
  }
  auto no_host = dds::udp_locator(":7412");
  ASSERT_FALSE(no_host.ok());
  EXPECT_NE(no_host.error().message.find("no host"), std::string::npos);
}

TEST(UdpLocator, NameThatDoesNotResolveIsAValidationError) {
  auto unknown = dds::udp_locator("streak-no-such-host.invalid:7412");
  ASSERT_FALSE(unknown.ok());
  EXPECT_EQ(unknown.error().code, ErrorCode::kValidation);
  EXPECT_NE(unknown.error().message.find("resolves to one now"), std::string::npos)
      << unknown.error().message;
}

TEST(ServiceContext, PeerWithoutANameYetIsLeftOutAndTheOthersKept) {
  dds::DdsConfig config;
  config.domain_id = kDomain;
  config.transport = dds::Transport::kLoopback;
  config.peers = {"streak-no-such-host.invalid", "127.0.0.1:7412"};
  auto ctx = dds::ServiceContext::create(config);
  ASSERT_TRUE(ctx.ok()) << ctx.error().message;
  fdds::DomainParticipantQos qos;
  ASSERT_EQ((*ctx)->participant()->get_qos(qos), ReturnCode_t::RETCODE_OK);
  const auto& peers = qos.wire_protocol().builtin.initialPeersList;
  const bool kept = std::any_of(peers.begin(), peers.end(), [](const rtps::Locator_t& locator) {
    return locator.port == 7412 && rtps::IPLocator::ip_to_string(locator) == "127.0.0.1";
  });
  EXPECT_TRUE(kept);
}

TEST(ServiceContext, BadPeerIsRefusedNamingIt) {
  dds::DdsConfig config;
  config.domain_id = kDomain;
  config.transport = dds::Transport::kLoopback;
  config.peers = {"127.0.0.1", "127.0.0.1:99999"};
  auto ctx = dds::ServiceContext::create(config);
  ASSERT_FALSE(ctx.ok());
  EXPECT_EQ(ctx.error().code, ErrorCode::kConfig);
  EXPECT_NE(ctx.error().message.find("peer '127.0.0.1:99999'"), std::string::npos)
      << ctx.error().message;
}

// Fast DDS 2.9 cannot secure the traffic with a Discovery Server: refused before any participant
// (or certificate) is made, with the reason.
TEST(ServiceContext, SecuredClientOfADiscoveryServerIsRefused) {
  dds::DdsConfig config;
  config.domain_id = kDomain;
  config.transport = dds::Transport::kLoopback;
  config.discovery_server = "127.0.0.1:11811";
  config.security.dir = "/nonexistent/security";
  config.security.identity = "predict";
  auto ctx = dds::ServiceContext::create(config);
  ASSERT_FALSE(ctx.ok());
  EXPECT_EQ(ctx.error().code, ErrorCode::kConfig);
  const std::string& message = ctx.error().message;
  EXPECT_NE(message.find("Discovery Server"), std::string::npos) << message;
  EXPECT_NE(message.find("2.10"), std::string::npos) << message;
  EXPECT_NE(message.find("--discovery-server 127.0.0.1:11811"), std::string::npos) << message;
}

// A Discovery Server with server id 0's GUID prefix (as `fast-discovery-server -i 0`) on
// 127.0.0.1 only.
class LoopbackDiscoveryServer {
 public:
  LoopbackDiscoveryServer() {
    auto* factory = fdds::DomainParticipantFactory::get_instance();
    fdds::DomainParticipantQos qos = factory->get_default_participant_qos();
    qos.name("discovery-server");
    auto& builtin = qos.wire_protocol().builtin;
    builtin.discovery_config.discoveryProtocol = rtps::DiscoveryProtocol_t::SERVER;
    std::istringstream(eprosima::fastdds::rtps::DEFAULT_ROS2_SERVER_GUIDPREFIX) >>
        qos.wire_protocol().prefix;
    rtps::Locator_t locator;
    rtps::IPLocator::setIPv4(locator, "127.0.0.1");
    locator.port = kServerPort;
    builtin.metatrafficUnicastLocatorList.push_back(locator);
    auto udp = std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>();
    udp->interfaceWhiteList.emplace_back("127.0.0.1");
    qos.transport().use_builtin_transports = false;
    qos.transport().user_transports.push_back(udp);
    participant_ = factory->create_participant(kDomain, qos);
  }
  ~LoopbackDiscoveryServer() {
    if (participant_ != nullptr) {
      fdds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
    }
  }
  bool ok() const { return participant_ != nullptr; }

 private:
  fdds::DomainParticipant* participant_ = nullptr;
};

std::unique_ptr<dds::ServiceContext> client(const char* name) {
  dds::DdsConfig config;
  config.domain_id = kDomain;
  config.transport = dds::Transport::kLoopback;
  config.participant_name = name;
  config.discovery_server = fmt::format("127.0.0.1:{}", kServerPort);
  auto ctx = dds::ServiceContext::create(config);
  EXPECT_TRUE(ctx.ok()) << (ctx.ok() ? "" : ctx.error().message);
  return ctx.ok() ? std::move(*ctx) : nullptr;
}

TEST(ServiceContext, ClientsOfADiscoveryServerMatchThroughIt) {
  LoopbackDiscoveryServer server;
  ASSERT_TRUE(server.ok());
  auto writer_ctx = client("ds-writer");
  auto reader_ctx = client("ds-reader");
  ASSERT_TRUE(writer_ctx && reader_ctx);
  for (auto* ctx : {writer_ctx.get(), reader_ctx.get()}) {
    EXPECT_EQ(
        ctx->participant()->get_qos().wire_protocol().builtin.discovery_config.discoveryProtocol,
        rtps::DiscoveryProtocol_t::CLIENT);
  }
  testing::Collector<msg::RejectPubSubType> rejects(*reader_ctx, dds::topics::kRejects);
  auto writer = dds::Writer<msg::RejectPubSubType>::create(*writer_ctx, dds::topics::kRejects);
  ASSERT_TRUE(writer.ok()) << writer.error().message;
  ASSERT_TRUE(wait_until([&] { return rejects.matched() == 1; }));
  msg::Reject reject;
  reject.service("discovery-test");
  reject.reason("through the Discovery Server");
  ASSERT_TRUE((*writer)->write(reject).ok());
  ASSERT_TRUE(wait_until([&] { return rejects.size() == 1; }));
  EXPECT_EQ(rejects.items().front().reason(), "through the Discovery Server");
}

}  // namespace
}  // namespace streak
