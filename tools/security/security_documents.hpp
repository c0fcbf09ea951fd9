// SPDX-License-Identifier: Apache-2.0
// The DDS Security documents of the pipeline, as XML to be signed (S/MIME) by the permissions CA:
// the governance (one rule for every domain: only authenticated participants join; discovery,
// liveliness and every topic encrypted and access-controlled) and the permissions of one
// identity, generated from the topic table (streak/dds/topics.hpp): it may publish exactly the
// topics its role writes and subscribe to exactly those its role reads; everything else is
// denied.
#pragma once

#include <string>

#include "streak/core/result.hpp"
#include "streak/dds/roles.hpp"

namespace streak::security {

struct Grant {
  std::string identity;  // the grant's name: the identity folder, e.g. "predict"
  dds::Role role = dds::Role::kEcho;
  std::string subject;     // the certificate's subject, RFC 2253 (openssl -nameopt RFC2253)
  std::string not_before;  // validity, UTC "YYYY-MM-DDTHH:MM:SS"
  std::string not_after;
};

std::string governance_xml();

// kConfig if the subject is empty or a validity time is not "YYYY-MM-DDTHH:MM:SS".
Result<std::string> permissions_xml(const Grant& grant);

}  // namespace streak::security
