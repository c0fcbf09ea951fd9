// SPDX-License-Identifier: Apache-2.0
// Governance and permissions XML (OMG DDS Security 1.1, section 9.4.1; Fast DDS parses the
// elements in the schema's order, so they are written in that order).
#include "security_documents.hpp"

#include <cctype>

#include <fmt/format.h>

#include "streak/dds/topics.hpp"

namespace streak::security {
namespace {

// Every valid DDS domain id: the grant does not pin the deployment's domain.
constexpr int kDomainMin = 0;
constexpr int kDomainMax = 232;

constexpr const char* kHeader = R"(<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance")";

std::string escape_xml(const std::string& text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

bool is_xml_datetime(const std::string& text) {
  constexpr const char* kShape = "dddd-dd-ddTdd:dd:dd";
  if (text.size() != std::char_traits<char>::length(kShape)) return false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const bool digit = std::isdigit(static_cast<unsigned char>(text[i])) != 0;
    if (kShape[i] == 'd' ? !digit : text[i] != kShape[i]) return false;
  }
  return true;
}

std::string domains_xml(const char* indent) {
  return fmt::format(
      "{0}<domains>\n{0}  <id_range><min>{1}</min><max>{2}</max></id_range>\n"
      "{0}</domains>\n",
      indent, kDomainMin, kDomainMax);
}

// <publish> or <subscribe> with the topics `in_set` selects, or "" when there are none.
template <class InSet>
std::string topics_xml(const char* element, dds::Naming naming, InSet in_set) {
  std::string topics;
  for (const dds::TopicAccess& topic : dds::kTopicAccess) {
    if (in_set(topic)) {
      topics +=
          fmt::format("            <topic>{}</topic>\n", dds::dds_topic_name(topic.name, naming));
    }
  }
  if (topics.empty()) return "";
  return fmt::format("        <{0}>\n          <topics>\n{1}          </topics>\n        </{0}>\n",
                     element, topics);
}

}  // namespace

Result<RtpsProtection> parse_rtps_protection(const std::string& text) {
  if (text == "SIGN") return RtpsProtection::kSign;
  if (text == "NONE") return RtpsProtection::kNone;
  return make_error(ErrorCode::kConfig, "rtps protection '{}' is not SIGN or NONE", text);
}

std::string governance_xml(RtpsProtection rtps_protection) {
  return fmt::format(R"({}
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_governance.xsd">
  <domain_access_rules>
    <domain_rule>
{}      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>
      <enable_join_access_control>true</enable_join_access_control>
      <discovery_protection_kind>ENCRYPT</discovery_protection_kind>
      <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>
      <rtps_protection_kind>{}</rtps_protection_kind>
      <topic_access_rules>
        <topic_rule>
          <topic_expression>*</topic_expression>
          <enable_discovery_protection>true</enable_discovery_protection>
          <enable_liveliness_protection>true</enable_liveliness_protection>
          <enable_read_access_control>true</enable_read_access_control>
          <enable_write_access_control>true</enable_write_access_control>
          <metadata_protection_kind>ENCRYPT</metadata_protection_kind>
          <data_protection_kind>ENCRYPT</data_protection_kind>
        </topic_rule>
      </topic_access_rules>
    </domain_rule>
  </domain_access_rules>
</dds>
)",
                     kHeader, domains_xml("      "),
                     rtps_protection == RtpsProtection::kSign ? "SIGN" : "NONE");
}

Result<std::string> permissions_xml(const Grant& grant) {
  if (grant.subject.empty()) return make_error(ErrorCode::kConfig, "empty certificate subject");
  for (const std::string* time : {&grant.not_before, &grant.not_after}) {
    if (!is_xml_datetime(*time)) {
      return make_error(ErrorCode::kConfig, "validity '{}' is not YYYY-MM-DDTHH:MM:SS", *time);
    }
  }
  const dds::Role role = grant.role;
  const std::string publish = topics_xml(
      "publish", grant.naming, [role](const auto& t) { return t.writers.contains(role); });
  const std::string subscribe = topics_xml(
      "subscribe", grant.naming, [role](const auto& t) { return t.readers.contains(role); });
  return fmt::format(R"({}
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_permissions.xsd">
  <permissions>
    <grant name="{}">
      <subject_name>{}</subject_name>
      <validity>
        <not_before>{}</not_before>
        <not_after>{}</not_after>
      </validity>
      <allow_rule>
{}{}{}      </allow_rule>
      <default>DENY</default>
    </grant>
  </permissions>
</dds>
)",
                     kHeader, escape_xml(grant.identity), escape_xml(grant.subject),
                     grant.not_before, grant.not_after, domains_xml("        "), publish,
                     subscribe);
}

}  // namespace streak::security
