#include "rtgnav_core/security.hpp"

#include <openssl/pem.h>

#include <cstdlib>
#include <filesystem>

#include "rtgnav_core/openssl_handles.hpp"

namespace fs = std::filesystem;

namespace rtgnav {
namespace {

std::string env(const char* name) {
  const char* value = std::getenv(name);
  return value ? value : "";
}

openssl::Store store_of(X509* trusted) {
  openssl::Store store(X509_STORE_new());
  if (!store || X509_STORE_add_cert(store.get(), trusted) != 1) {
    throw SecurityError("OpenSSL cannot build a certificate store: " + openssl::take_errors());
  }
  return store;
}

// `certificate` chains to `ca` and every certificate on the way is valid now.
void verify_issued_by(X509* certificate, const std::string& path, X509* ca, const std::string& ca_path) {
  openssl::Store store = store_of(ca);
  openssl::StoreContext context(X509_STORE_CTX_new());
  if (!context || X509_STORE_CTX_init(context.get(), store.get(), certificate, nullptr) != 1) {
    throw SecurityError("OpenSSL cannot verify " + path + ": " + openssl::take_errors());
  }
  if (X509_verify_cert(context.get()) != 1) {
    const int error = X509_STORE_CTX_get_error(context.get());
    throw SecurityError(path + ": " + X509_verify_cert_error_string(error) + " (verified against " + ca_path + ")");
  }
}

// An S/MIME document (governance.p7s, permissions.p7s) signed by `ca`.
void verify_signed_by(const std::string& path, X509* ca, const std::string& ca_path) {
  BIO* content_bio = nullptr;
  openssl::Pkcs7 signed_document(SMIME_read_PKCS7(openssl::open_file(path).get(), &content_bio));
  openssl::Bio content(content_bio);
  if (!signed_document) {
    throw SecurityError(path + ": not an S/MIME signed document (" + openssl::take_errors() + ")");
  }
  openssl::Store store = store_of(ca);
  openssl::Bio verified(BIO_new(BIO_s_mem()));
  if (PKCS7_verify(signed_document.get(), nullptr, store.get(), content.get(), verified.get(), PKCS7_TEXT) != 1) {
    throw SecurityError(path + ": its signature does not verify against " + ca_path + " (" + openssl::take_errors() +
                        "): tampered with, or signed by another permissions CA");
  }
}

}  // namespace

namespace openssl {

Bio open_file(const std::string& path) {
  Bio bio(BIO_new_file(path.c_str(), "r"));
  if (!bio) {
    take_errors();
    throw SecurityError(path + ": cannot be read");
  }
  return bio;
}

Certificate read_certificate(const std::string& path) {
  Certificate certificate(PEM_read_bio_X509(open_file(path).get(), nullptr, nullptr, nullptr));
  if (!certificate) throw SecurityError(path + ": not a PEM certificate (" + take_errors() + ")");
  return certificate;
}

Key read_private_key(const std::string& path) {
  Key key(PEM_read_bio_PrivateKey(open_file(path).get(), nullptr, nullptr, nullptr));
  if (!key) throw SecurityError(path + ": not a PEM private key (" + take_errors() + ")");
  return key;
}

}  // namespace openssl

SecuritySettings security_settings_from_environment(const std::string& enclave_argument) {
  SecuritySettings settings;
  settings.enabled = env("ROS_SECURITY_ENABLE") == "true";  // exactly as rcl: nothing else turns it on
  settings.enforce = env("ROS_SECURITY_STRATEGY") == "Enforce";
  settings.keystore = env("ROS_SECURITY_KEYSTORE");
  const std::string override_name = env("ROS_SECURITY_ENCLAVE_OVERRIDE");
  settings.enclave = !override_name.empty() ? override_name : !enclave_argument.empty() ? enclave_argument : "/";
  if (settings.enclave.front() != '/') {
    throw SecurityError("ROS_SECURITY_ENCLAVE_OVERRIDE='" + settings.enclave +
                        "' is not an enclave name (a fully qualified namespace, like /rtgnav/planner)");
  }
  if (!settings.keystore.empty()) {
    settings.enclave_directory = (fs::path(settings.keystore) / "enclaves").string();
    if (settings.enclave != "/") settings.enclave_directory += settings.enclave;
  }
  return settings;
}

const std::vector<std::string>& enclave_file_names() {
  static const std::vector<std::string> names = {"identity_ca.cert.pem",    "cert.pem",       "key.pem",
                                                 "permissions_ca.cert.pem", "governance.p7s", "permissions.p7s"};
  return names;
}

void validate_enclave_files(const std::string& directory) {
  auto file = [&](const char* name) { return (fs::path(directory) / name).string(); };
  const std::string identity_ca_path = file("identity_ca.cert.pem"), cert_path = file("cert.pem"),
                    key_path = file("key.pem"), permissions_ca_path = file("permissions_ca.cert.pem");
  const openssl::Certificate identity_ca = openssl::read_certificate(identity_ca_path);
  verify_issued_by(identity_ca.get(), identity_ca_path, identity_ca.get(), identity_ca_path);
  const openssl::Certificate certificate = openssl::read_certificate(cert_path);
  verify_issued_by(certificate.get(), cert_path, identity_ca.get(), identity_ca_path);

  const openssl::Key key = openssl::read_private_key(key_path);
  if (X509_check_private_key(certificate.get(), key.get()) != 1) {
    openssl::take_errors();
    throw SecurityError(key_path + ": not the private key of " + cert_path);
  }

  const openssl::Certificate permissions_ca = openssl::read_certificate(permissions_ca_path);
  verify_issued_by(permissions_ca.get(), permissions_ca_path, permissions_ca.get(), permissions_ca_path);
  verify_signed_by(file("governance.p7s"), permissions_ca.get(), permissions_ca_path);
  verify_signed_by(file("permissions.p7s"), permissions_ca.get(), permissions_ca_path);
}

ParticipantSecurity participant_security(const SecuritySettings& settings) {
  ParticipantSecurity security;
  if (!settings.enabled) return security;
  const std::string strategy_hint = settings.enforce ? "" : " (ROS_SECURITY_STRATEGY is not Enforce)";
  // Permissive: what is missing only warns, and the participant runs unsecured, as in ROS 2.
  auto missing = [&](const std::string& what) {
    if (settings.enforce) throw SecurityError("SECURITY ERROR: " + what);
    security.warning = "SECURITY: " + what + ": running without security" + strategy_hint;
    return security;
  };
  if (settings.keystore.empty()) return missing("ROS_SECURITY_ENABLE=true but ROS_SECURITY_KEYSTORE is not set");
  if (!fs::is_directory(settings.enclave_directory)) {
    return missing("directory '" + settings.enclave_directory + "' does not exist (enclave '" + settings.enclave +
                   "' in keystore '" + settings.keystore + "')");
  }
  for (const std::string& name : enclave_file_names()) {
    const fs::path path = fs::path(settings.enclave_directory) / name;
    if (!fs::exists(path)) return missing("couldn't find all security files: '" + path.string() + "' is missing");
  }
  // Files that are there but wrong are an error in either strategy: a deployment to mend.
  validate_enclave_files(settings.enclave_directory);
  auto uri = [&](const std::string& name) {
    return "file://" + fs::absolute(fs::path(settings.enclave_directory) / name).lexically_normal().string();
  };
  security.properties = {
      {"dds.sec.auth.plugin", "builtin.PKI-DH"},
      {"dds.sec.auth.builtin.PKI-DH.identity_ca", uri("identity_ca.cert.pem")},
      {"dds.sec.auth.builtin.PKI-DH.identity_certificate", uri("cert.pem")},
      {"dds.sec.auth.builtin.PKI-DH.private_key", uri("key.pem")},
      {"dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC"},
      {"dds.sec.access.plugin", "builtin.Access-Permissions"},
      {"dds.sec.access.builtin.Access-Permissions.permissions_ca", uri("permissions_ca.cert.pem")},
      {"dds.sec.access.builtin.Access-Permissions.governance", uri("governance.p7s")},
      {"dds.sec.access.builtin.Access-Permissions.permissions", uri("permissions.p7s")},
  };
  return security;
}

}  // namespace rtgnav
