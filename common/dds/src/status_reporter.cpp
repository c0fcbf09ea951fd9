// SPDX-License-Identifier: Apache-2.0
// Heartbeats and rejects of one service.
#include "streak/dds/status_reporter.hpp"

#include <spdlog/spdlog.h>

namespace streak::dds {

Result<std::unique_ptr<StatusReporter>> StatusReporter::create(ServiceContext& ctx,
                                                               std::string service) {
  auto status = Writer<msg::ServiceStatusPubSubType>::create(ctx, topics::kStatus);
  if (!status) return status.error();
  auto rejects = Writer<msg::RejectPubSubType>::create(ctx, topics::kRejects);
  if (!rejects) return rejects.error();
  return std::unique_ptr<StatusReporter>(
      new StatusReporter(ctx, std::move(service), std::move(*status), std::move(*rejects)));
}

StatusReporter::StatusReporter(const ServiceContext& ctx, std::string service,
                               std::unique_ptr<Writer<msg::ServiceStatusPubSubType>> status,
                               std::unique_ptr<Writer<msg::RejectPubSubType>> rejects)
    : ctx_(ctx),
      service_(std::move(service)),
      status_(std::move(status)),
      rejects_(std::move(rejects)) {}

void StatusReporter::reject(const std::string& topic, const std::string& source,
                            const std::string& reason) {
  const std::uint64_t n = ++n_rejected_;
  spdlog::warn("rejected {} from {}: {}", source, topic, reason);
  msg::Reject message;
  message.service(service_);
  message.topic(topic);
  message.source(source);
  message.reason(reason);
  message.n_rejected(n);
  std::lock_guard lock(mutex_);
  if (auto written = rejects_->write(message, std::chrono::seconds(5)); !written) {
    spdlog::warn("{}", written.error().message);
  }
}

void StatusReporter::heartbeat(msg::ServiceState state, const std::string& detail, bool force) {
  const auto now = std::chrono::steady_clock::now();
  std::lock_guard lock(mutex_);
  if (!force && now - last_beat_ < period_) return;
  last_beat_ = now;
  msg::ServiceStatus message;
  message.service(service_);
  message.state(state);
  message.uptime_ms(static_cast<std::uint64_t>(
      std::chrono::duration_cast<std::chrono::milliseconds>(now - started_).count()));
  message.n_received(n_received_);
  message.n_published(n_published_);
  message.n_rejected(n_rejected_);
  message.detail(detail);
  message.participant(ctx_.participant_key());
  // A handshake takes well under a second; a few seconds without one is worth naming.
  for (const auto& peer : ctx_.unauthenticated_peers(std::chrono::seconds(5))) {
    msg::UnauthenticatedPeer named;
    named.participant(peer.participant);
    named.name(peer.name);
    named.role(role_name(peer.role));
    named.waiting_ms(static_cast<std::uint64_t>(peer.waiting.count()));
    named.topics(fmt::format("{}", fmt::join(peer.topics, ", ")));
    message.unauthenticated_peers().push_back(std::move(named));
  }
  // Best effort by design: a heartbeat nobody reads is not an error.
  (void)status_->write(message, std::chrono::seconds(1));
}

}  // namespace streak::dds
