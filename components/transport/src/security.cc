// The checks of one identity's security files with OpenSSL (libcrypto), before the vendor's
// plugins see them: a bad file is then a configuration error named by its path, not a
// handshake that silently never completes.

#include "imp/transport/security.h"

#include <openssl/err.h>
#include <openssl/pem.h>
#include <openssl/pkcs7.h>
#include <openssl/x509.h>
#include <openssl/x509_vfy.h>

#include <fstream>
#include <memory>
#include <string>

#include "imp/transport/transport.h"

namespace imp::transport {
namespace {

template <class T, void (*Free)(T*)>
struct Deleter {
  void operator()(T* p) const { Free(p); }
};
using Bio = std::unique_ptr<BIO, Deleter<BIO, BIO_free_all>>;
using Cert = std::unique_ptr<X509, Deleter<X509, X509_free>>;
using Key = std::unique_ptr<EVP_PKEY, Deleter<EVP_PKEY, EVP_PKEY_free>>;
using Store = std::unique_ptr<X509_STORE, Deleter<X509_STORE, X509_STORE_free>>;
using StoreContext = std::unique_ptr<X509_STORE_CTX, Deleter<X509_STORE_CTX, X509_STORE_CTX_free>>;
using Pkcs7 = std::unique_ptr<PKCS7, Deleter<PKCS7, PKCS7_free>>;
using Crl = std::unique_ptr<X509_CRL, Deleter<X509_CRL, X509_CRL_free>>;

// The last OpenSSL error as text (and the queue cleared), for a message.
std::string OpensslError() {
  const unsigned long code = ERR_get_error();
  ERR_clear_error();
  if (code == 0) return "unknown OpenSSL error";
  char text[256];
  ERR_error_string_n(code, text, sizeof text);
  return text;
}

[[noreturn]] void Fail(const std::string& path, const std::string& what) {
  throw TransportError("security file " + path + ": " + what);
}

Bio OpenFile(const std::string& path) {
  Bio bio(BIO_new_file(path.c_str(), "r"));
  if (!bio) Fail(path, "cannot be read");
  return bio;
}

Cert ReadCertificate(const std::string& path) {
  Bio bio = OpenFile(path);
  Cert cert(PEM_read_bio_X509(bio.get(), nullptr, nullptr, nullptr));
  if (!cert) Fail(path, "not a PEM certificate (" + OpensslError() + ")");
  return cert;
}

// The revocation list at `path`, its signature verified with `ca`'s key.
Crl ReadCrl(const std::string& path, X509* ca, const std::string& ca_path) {
  Bio bio = OpenFile(path);
  Crl crl(PEM_read_bio_X509_CRL(bio.get(), nullptr, nullptr, nullptr));
  if (!crl) Fail(path, "not a PEM revocation list (" + OpensslError() + ")");
  EVP_PKEY* key = X509_get0_pubkey(ca);
  if (key == nullptr || X509_CRL_verify(crl.get(), key) != 1) {
    ERR_clear_error();
    Fail(path, "not signed by " + ca_path);
  }
  return crl;
}

// Verifies `cert` against the one trusted `ca`, validity period included, and against the CA's
// revocation list `crl` when there is one.
void VerifyCertificate(const std::string& path, X509* cert, X509* ca, const std::string& ca_path,
                       X509_CRL* crl) {
  Store store(X509_STORE_new());
  StoreContext ctx(X509_STORE_CTX_new());
  if (!store || !ctx || X509_STORE_add_cert(store.get(), ca) != 1 ||
      (crl != nullptr && (X509_STORE_add_crl(store.get(), crl) != 1 ||
                          X509_STORE_set_flags(store.get(), X509_V_FLAG_CRL_CHECK) != 1)) ||
      X509_STORE_CTX_init(ctx.get(), store.get(), cert, nullptr) != 1) {
    Fail(path, "cannot be verified (" + OpensslError() + ")");
  }
  if (X509_verify_cert(ctx.get()) != 1) {
    const int error = X509_STORE_CTX_get_error(ctx.get());
    Fail(path,
         std::string(X509_verify_cert_error_string(error)) + " (checked against " + ca_path + ")");
  }
}

// Verifies the S/MIME signature of `path` by `ca`; returns the signed text.
std::string VerifiedDocument(const std::string& path, X509* ca, const std::string& ca_path) {
  Bio bio = OpenFile(path);
  BIO* content_raw = nullptr;
  Pkcs7 p7(SMIME_read_PKCS7(bio.get(), &content_raw));
  Bio content(content_raw);
  if (!p7) Fail(path, "not an S/MIME signed document (" + OpensslError() + ")");
  Store store(X509_STORE_new());
  if (!store || X509_STORE_add_cert(store.get(), ca) != 1) Fail(path, OpensslError());
  Bio out(BIO_new(BIO_s_mem()));
  if (PKCS7_verify(p7.get(), nullptr, store.get(), content.get(), out.get(), PKCS7_TEXT) != 1) {
    Fail(path, "signature does not verify with " + ca_path + " (" + OpensslError() + ")");
  }
  char* data = nullptr;
  const long size = BIO_get_mem_data(out.get(), &data);
  return std::string(data, static_cast<std::size_t>(size));
}

std::string CommonName(X509* cert) {
  char name[256] = {};
  X509_NAME_get_text_by_NID(X509_get_subject_name(cert), NID_commonName, name, sizeof name);
  return name;
}

}  // namespace

SecurityFiles SecurityFilesIn(const std::string& folder) {
  const std::string dir = folder.empty() || folder.back() == '/' ? folder : folder + "/";
  const std::string crl = dir + "identity_crl.pem";
  return {dir + "identity_ca.pem",
          dir + "cert.pem",
          dir + "key.pem",
          dir + "permissions_ca.pem",
          dir + "governance.p7s",
          dir + "permissions.p7s",
          std::ifstream(crl) ? crl : std::string()};
}

void CheckSecurityFiles(const SecurityFiles& files) {
  const Cert identity_ca = ReadCertificate(files.identity_ca);
  const Cert cert = ReadCertificate(files.certificate);
  const Crl crl = files.identity_crl.empty()
                      ? Crl()
                      : ReadCrl(files.identity_crl, identity_ca.get(), files.identity_ca);
  VerifyCertificate(files.certificate, cert.get(), identity_ca.get(), files.identity_ca, crl.get());
  {
    Bio bio = OpenFile(files.private_key);
    const Key key(PEM_read_bio_PrivateKey(bio.get(), nullptr, nullptr, nullptr));
    if (!key)
      Fail(files.private_key, "not an unencrypted PEM private key (" + OpensslError() + ")");
    if (X509_check_private_key(cert.get(), key.get()) != 1) {
      ERR_clear_error();
      Fail(files.private_key, "is not the key of " + files.certificate);
    }
  }
  const Cert permissions_ca = ReadCertificate(files.permissions_ca);
  VerifiedDocument(files.governance, permissions_ca.get(), files.permissions_ca);
  const std::string permissions =
      VerifiedDocument(files.permissions, permissions_ca.get(), files.permissions_ca);
  const std::string cn = "CN=" + CommonName(cert.get());
  if (permissions.find(cn) == std::string::npos) {
    Fail(files.permissions, "grants nothing to the subject " + cn + " of " + files.certificate);
  }
}

}  // namespace imp::transport
