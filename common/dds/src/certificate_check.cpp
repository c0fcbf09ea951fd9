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
struct CrlFree {
  void operator()(X509_CRL* c) const { X509_CRL_free(c); }
};
using X509Ptr = std::unique_ptr<X509, X509Free>;
using CrlPtr = std::unique_ptr<X509_CRL, CrlFree>;

Result<X509Ptr> read_pem(const fs::path& path) {
  std::unique_ptr<BIO, decltype(&BIO_free)> bio(BIO_new_file(path.c_str(), "r"), &BIO_free);
  if (!bio) return make_error(ErrorCode::kIo, "{}: cannot open", path.string());
  X509Ptr cert(PEM_read_bio_X509(bio.get(), nullptr, nullptr, nullptr));
  if (!cert) return make_error(ErrorCode::kConfig, "{}: not a PEM certificate", path.string());
  return cert;
}

Result<CrlPtr> read_crl(const fs::path& path) {
  std::unique_ptr<BIO, decltype(&BIO_free)> bio(BIO_new_file(path.c_str(), "r"), &BIO_free);
  if (!bio) return make_error(ErrorCode::kIo, "{}: cannot open", path.string());
  CrlPtr crl(PEM_read_bio_X509_CRL(bio.get(), nullptr, nullptr, nullptr));
  if (!crl) {
    return make_error(ErrorCode::kConfig,
                      "{}: not a PEM revocation list (make-certs.sh rewrites it)", path.string());
  }
  return crl;
}

std::string explain(int error, const fs::path& ca, const fs::path& crl) {
  switch (error) {
    case X509_V_ERR_CERT_HAS_EXPIRED:
      return "has expired (make a new one: remove its folder and run make-certs.sh)";
    case X509_V_ERR_CERT_NOT_YET_VALID: return "is not valid yet (check the clock)";
    case X509_V_ERR_UNABLE_TO_GET_ISSUER_CERT_LOCALLY:
    case X509_V_ERR_CERT_SIGNATURE_FAILURE: return "is not issued by the CA " + ca.string();
    case X509_V_ERR_CERT_REVOKED:
      return "is revoked (" + crl.string() +
             "): to issue it anew, remove its folder and run make-certs.sh";
    // A CRL Fast DDS cannot use makes it refuse every peer, so these are refused here too.
    case X509_V_ERR_CRL_HAS_EXPIRED:
      return "cannot be checked: the revocation list " + crl.string() +
             " has expired (run make-certs.sh to renew it)";
    case X509_V_ERR_CRL_NOT_YET_VALID:
      return "cannot be checked: the revocation list " + crl.string() +
             " is not valid yet (check the clock)";
    case X509_V_ERR_UNABLE_TO_GET_CRL:
    case X509_V_ERR_CRL_SIGNATURE_FAILURE:
      return "cannot be checked: the revocation list " + crl.string() + " is not the CA's (" +
             ca.string() + ")";
    default: return X509_verify_cert_error_string(error);
  }
}

}  // namespace

Status check_certificate(const fs::path& ca, const fs::path& certificate, const fs::path& crl) {
  auto ca_cert = read_pem(ca);
  if (!ca_cert) return ca_cert.error();
  auto cert = read_pem(certificate);
  if (!cert) return cert.error();
  std::unique_ptr<X509_STORE, StoreFree> store(X509_STORE_new());
  std::unique_ptr<X509_STORE_CTX, StoreCtxFree> ctx(X509_STORE_CTX_new());
  if (!store || !ctx || X509_STORE_add_cert(store.get(), ca_cert->get()) != 1) {
    return make_error(ErrorCode::kConfig, "{}: cannot set up its verification",
                      certificate.string());
  }
  if (!crl.empty()) {
    auto list = read_crl(crl);
    if (!list) return list.error();
    // The leaf only (X509_V_FLAG_CRL_CHECK, not _ALL), as Fast DDS's PKI-DH plugin checks it.
    if (X509_STORE_add_crl(store.get(), list->get()) != 1 ||
        X509_STORE_set_flags(store.get(), X509_V_FLAG_CRL_CHECK) != 1) {
      return make_error(ErrorCode::kConfig, "{}: cannot set up its verification with {}",
                        certificate.string(), crl.string());
    }
  }
  if (X509_STORE_CTX_init(ctx.get(), store.get(), cert->get(), nullptr) != 1) {
    return make_error(ErrorCode::kConfig, "{}: cannot set up its verification",
                      certificate.string());
  }
  if (X509_verify_cert(ctx.get()) == 1) return ok_status();
  return make_error(ErrorCode::kConfig, "{}: the certificate {}", certificate.string(),
                    explain(X509_STORE_CTX_get_error(ctx.get()), ca, crl));
}

}  // namespace streak::dds::detail
