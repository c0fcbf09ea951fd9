// SPDX-License-Identifier: Apache-2.0
// The participant key check of detail/subject_key.hpp, with OpenSSL as Fast DDS's PKI-DH does it.
#include "detail/subject_key.hpp"

#include <array>
#include <memory>
#include <string>

#include <openssl/evp.h>
#include <openssl/x509.h>

namespace streak::dds::detail {
namespace {

using NamePtr = std::unique_ptr<X509_NAME, decltype(&X509_NAME_free)>;

// "/O=STREAK/OU=train/CN=train" -> the X509_NAME with those entries, in that order.
NamePtr parse_oneline(std::string_view subject) {
  NamePtr name(X509_NAME_new(), &X509_NAME_free);
  if (!name || subject.empty() || subject.front() != '/') return NamePtr(nullptr, &X509_NAME_free);
  std::size_t at = 1;
  while (at < subject.size()) {
    const std::size_t end = std::min(subject.find('/', at), subject.size());
    const std::string_view entry = subject.substr(at, end - at);
    const std::size_t equals = entry.find('=');
    if (equals == std::string_view::npos || equals == 0) return NamePtr(nullptr, &X509_NAME_free);
    const std::string field(entry.substr(0, equals));
    const std::string value(entry.substr(equals + 1));
    if (X509_NAME_add_entry_by_txt(name.get(), field.c_str(), MBSTRING_UTF8,
                                   reinterpret_cast<const unsigned char*>(value.data()),
                                   static_cast<int>(value.size()), -1, 0) != 1) {
      return NamePtr(nullptr, &X509_NAME_free);
    }
    at = end + 1;
  }
  return name;
}

}  // namespace

bool subject_matches_participant_key(std::string_view subject,
                                     const eprosima::fastrtps::rtps::GuidPrefix_t& prefix) {
  const NamePtr name = parse_oneline(subject);
  if (!name) return false;
  std::array<unsigned char, EVP_MAX_MD_SIZE> digest{};
  unsigned int length = 0;
  if (X509_NAME_digest(name.get(), EVP_sha256(), digest.data(), &length) != 1 || length < 6) {
    return false;
  }
  // The key is 1 bit set, then the digest's first 47 bits (PKIDH adjust_participant_key).
  const auto* key = prefix.value;
  if ((key[0] & 0x80) == 0) return false;
  for (int i = 0; i < 6; ++i) {
    const unsigned next = i < 5 ? static_cast<unsigned>(key[i + 1]) >> 7 : 0u;
    auto bits = static_cast<unsigned char>((static_cast<unsigned>(key[i]) << 1) | next);
    unsigned char expected = digest[static_cast<std::size_t>(i)];
    if (i == 5) {
      bits &= 0xFE;
      expected &= 0xFE;
    }
    if (bits != expected) return false;
  }
  return true;
}

}  // namespace streak::dds::detail
