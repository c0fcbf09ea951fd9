// SPDX-License-Identifier: Apache-2.0
// X.509 verification with OpenSSL, the library Fast DDS's PKI-DH plugin uses itself.
#include "detail/certificate_check.hpp"

#include <memory>

#include <openssl/pem.h>
#include <openssl/x509.h>
#include <openssl/x509_vfy.h>

namespace streak::dds::detail {
namespace {

namespace fs = std::filesystem;

struct X509Free {
  void operator()(X509* x) const { X509_free(x); }
};
struct StoreFree {
  void operator()(X509_STORE* s) const { X509_STORE_free(s); }
};
struct StoreCtxFree {
  void operator()(X509_STORE_CTX* c) const { X509_STORE_CTX_free(c); }
};
using X509Ptr = std::unique_ptr<X509, X509Free>;

Result<X509Ptr> read_pem(const fs::path& path) {
  std::unique_ptr<BIO, decltype(&BIO_free)> bio(BIO_new_file(path.c_str(), "r"), &BIO_free);
  if (!bio) return make_error(ErrorCode::kIo, "{}: cannot open", path.string());
  X509Ptr cert(PEM_read_bio_X509(bio.get(), nullptr, nullptr, nullptr));
  if (!cert) return make_error(ErrorCode::kConfig, "{}: not a PEM certificate", path.string());
  return cert;
}

std::string explain(int error, const fs::path& ca) {
  switch (error) {
    case X509_V_ERR_CERT_HAS_EXPIRED:
      return "has expired (make a new one: remove its folder and run make-certs.sh)";
    case X509_V_ERR_CERT_NOT_YET_VALID: return "is not valid yet (check the clock)";
    case X509_V_ERR_UNABLE_TO_GET_ISSUER_CERT_LOCALLY:
    case X509_V_ERR_CERT_SIGNATURE_FAILURE: return "is not issued by the CA " + ca.string();
    default: return X509_verify_cert_error_string(error);
  }
}

}  // namespace

Status check_certificate(const fs::path& ca, const fs::path& certificate) {
  auto ca_cert = read_pem(ca);
  if (!ca_cert) return ca_cert.error();
  auto cert = read_pem(certificate);
  if (!cert) return cert.error();
  std::unique_ptr<X509_STORE, StoreFree> store(X509_STORE_new());
  std::unique_ptr<X509_STORE_CTX, StoreCtxFree> ctx(X509_STORE_CTX_new());
  if (!store || !ctx || X509_STORE_add_cert(store.get(), ca_cert->get()) != 1 ||
      X509_STORE_CTX_init(ctx.get(), store.get(), cert->get(), nullptr) != 1) {
    return make_error(ErrorCode::kConfig, "{}: cannot set up its verification",
                      certificate.string());
  }
  if (X509_verify_cert(ctx.get()) == 1) return ok_status();
  return make_error(ErrorCode::kConfig, "{}: the certificate {}", certificate.string(),
                    explain(X509_STORE_CTX_get_error(ctx.get()), ca));
}

}  // namespace streak::dds::detail
