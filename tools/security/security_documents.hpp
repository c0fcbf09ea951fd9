// SPDX-License-Identifier: Apache-2.0
// The DDS Security documents of the pipeline, as XML to be signed (S/MIME) by the permissions CA:
// the governance (one rule for every domain: only authenticated participants join; endpoint
// discovery, liveliness and every topic encrypted and access-controlled; every RTPS message
// between authenticated participants signed, unless NONE is asked for) and the permissions of one
// identity, generated from the topic table (streak/dds/topics.hpp): it may publish exactly the
// topics its role writes and subscribe to exactly those its role reads; everything else is
// denied.
#pragma once

#include <string>

#include "streak/core/result.hpp"
#include "streak/dds/naming.hpp"
#include "streak/dds/roles.hpp"

namespace streak::security {

struct Grant {
  std::string identity;  // the grant's name: the identity folder, e.g. "predict"
  dds::Role role = dds::Role::kEcho;
  std::string subject;     // the certificate's subject, RFC 2253 (openssl -nameopt RFC2253)
  std::string not_before;  // validity, UTC "YYYY-MM-DDTHH:MM:SS"
  std::string not_after;
  // The topic names granted: those the services use with the same --naming (a ROS 2 node of the
  // robot's role needs kRos2, rt/streak/...).
  dds::Naming naming = dds::Naming::kPlain;
};

// rtps_protection_kind: with kSign every RTPS message to an authenticated participant carries a
// GMAC of the whole message (its header and INFO submessages too, which no topic rule covers);
// kNone leaves only the per-topic and discovery protection. Signed, not encrypted: the topic
// rules already encrypt the data and metadata.
enum class RtpsProtection { kSign, kNone };

// kConfig unless `text` is "SIGN" or "NONE", the governance's spelling.
Result<RtpsProtection> parse_rtps_protection(const std::string& text);

// kNone by default: with kSign, Fast DDS 2.9.1 aborts when participants join and leave (README).
std::string governance_xml(RtpsProtection rtps_protection = RtpsProtection::kNone);

// kConfig if the subject is empty or a validity time is not "YYYY-MM-DDTHH:MM:SS".
Result<std::string> permissions_xml(const Grant& grant);

}  // namespace streak::security
