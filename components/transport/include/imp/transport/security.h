#pragma once

// DDS Security (OMG DDS-Security 1.1 builtin plugins: PKI-DH authentication, Permissions
// access control, AES-GCM-GMAC cryptography) for one participant: the files of its identity,
// found in one folder made by `imp_deploy keys`, and their checks before any DDS entity exists.

#include <string>

namespace imp::transport {

/// The files of one participant's identity (absolute or relative paths, PEM and S/MIME): six,
/// and the identity CA's revocation list where the folder has one.
struct SecurityFiles {
  std::string identity_ca;     ///< identity_ca.pem: the CA that signs every identity
  std::string certificate;     ///< cert.pem: this participant's X.509 identity
  std::string private_key;     ///< key.pem: its private key (unencrypted PEM)
  std::string permissions_ca;  ///< permissions_ca.pem: the CA that signs both documents
  std::string governance;      ///< governance.p7s: the domain's protection rules, signed
  std::string permissions;     ///< permissions.p7s: what this identity may publish/subscribe
  /// identity_crl.pem: the certificates the identity CA revoked (both vendors then refuse a
  /// remote participant holding one); empty when the folder has none.
  std::string identity_crl;
};

/// The files of the identity in `folder` (names as listed in SecurityFiles; identity_crl only if
/// that file exists).
SecurityFiles SecurityFilesIn(const std::string& folder);

/// Checks what the vendors would otherwise refuse only at the handshake, or silently: every file
/// is readable, the certificate is within its validity period, signed by the identity CA and not
/// revoked by its revocation list (itself signed by that CA), the
/// key is the certificate's, both documents carry a valid S/MIME signature of the permissions CA
/// and the permissions name the certificate's subject. Throws TransportError naming the file
/// and what is wrong.
void CheckSecurityFiles(const SecurityFiles& files);

}  // namespace imp::transport
