#include "keystore.hpp"

#include <openssl/bn.h>
#include <openssl/pem.h>
#include <openssl/x509v3.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <ctime>
#include <filesystem>

#include "rtgnav_core/context.hpp"
#include "rtgnav_core/names.hpp"
#include "rtgnav_core/openssl_handles.hpp"
#include "rtgnav_core/security.hpp"
#include "security_policy.hpp"

namespace fs = std::filesystem;
namespace ossl = rtgnav::openssl;

namespace rtgnav_tools::security {
namespace {

constexpr const char* kCommonName = "sros2CA";  // SROS2's CA subject: keystores read the same

fs::path enclaves_dir(const std::string& keystore) { return fs::path(keystore) / "enclaves"; }
fs::path public_dir(const std::string& keystore) { return fs::path(keystore) / "public"; }
fs::path private_dir(const std::string& keystore) { return fs::path(keystore) / "private"; }

bool is_keystore(const std::string& keystore) {
  return fs::is_regular_file(public_dir(keystore) / "permissions_ca.cert.pem") &&
         fs::is_regular_file(public_dir(keystore) / "identity_ca.cert.pem") &&
         fs::is_regular_file(private_dir(keystore) / "permissions_ca.key.pem") &&
         fs::is_regular_file(private_dir(keystore) / "identity_ca.key.pem") &&
         fs::is_regular_file(enclaves_dir(keystore) / "governance.p7s");
}

void require_keystore(const std::string& keystore) {
  if (!is_keystore(keystore)) {
    throw KeystoreError("'" + keystore + "' is not a keystore (make one with `rtgnav security create_keystore " +
                        keystore + "`)");
  }
}

fs::path enclave_dir(const std::string& keystore, const std::string& enclave) {
  try {
    rtgnav::validate_namespace(enclave);  // rcl's rule for enclave names
  } catch (const std::exception& error) {
    throw KeystoreError("'" + enclave + "' is not an enclave name (a fully qualified namespace like /rtgnav/planner): " +
                        error.what());
  }
  return enclave == "/" ? enclaves_dir(keystore) : enclaves_dir(keystore) / enclave.substr(1);
}

// The domain the documents name: ROS_DOMAIN_ID, read as every participant reads it.
int domain_id() { return rtgnav::domain_id_from_environment(); }

[[noreturn]] void openssl_failed(const std::string& what) {
  throw KeystoreError("OpenSSL could not " + what + ": " + ossl::take_errors());
}

// A private key is created 0600 (never readable by others, not even for a moment).
void write_file(const fs::path& path, const std::string& content, bool secret = false) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, secret ? 0600 : 0644);
  bool written = fd >= 0 && (!secret || ::fchmod(fd, 0600) == 0);  // an existing file keeps its mode otherwise
  for (size_t done = 0; written && done < content.size();) {
    const ssize_t n = ::write(fd, content.data() + done, content.size() - done);
    written = n > 0;
    done += written ? static_cast<size_t>(n) : 0;
  }
  if (fd >= 0 && ::close(fd) != 0) written = false;
  if (!written) throw KeystoreError(path.string() + ": cannot be written");
}

// A relative symlink, as SROS2 makes them (the keystore can be moved as a whole).
void link(const fs::path& target, const fs::path& link_path) {
  std::error_code ignored;
  if (fs::is_symlink(link_path) || fs::exists(link_path)) fs::remove(link_path, ignored);
  // Lexically, as SROS2's os.path.relpath: to identity_ca.cert.pem, not to what it links to.
  const fs::path from = fs::absolute(link_path.parent_path()).lexically_normal();
  fs::create_symlink(fs::absolute(target).lexically_normal().lexically_relative(from), link_path);
}

// What was written to a memory BIO.
std::string text_of(BIO* memory) {
  char* data = nullptr;
  const long size = BIO_get_mem_data(memory, &data);
  return std::string(data, static_cast<size_t>(size));
}

std::string pem_of(X509* certificate) {
  ossl::Bio out(BIO_new(BIO_s_mem()));
  if (!out || PEM_write_bio_X509(out.get(), certificate) != 1) openssl_failed("write a certificate");
  return text_of(out.get());
}

std::string pem_of(EVP_PKEY* key) {
  ossl::Bio out(BIO_new(BIO_s_mem()));  // PKCS#8, unencrypted, as SROS2 writes its keys
  if (!out || PEM_write_bio_PrivateKey(out.get(), key, nullptr, nullptr, 0, nullptr, nullptr) != 1) {
    openssl_failed("write a private key");
  }
  return text_of(out.get());
}

// DDS Security (9.3.1) asks for ECDSA on prime256v1.
ossl::Key new_key() {
  ossl::Key key(EVP_PKEY_Q_keygen(nullptr, nullptr, "EC", "P-256"));
  if (!key) openssl_failed("make an EC P-256 key");
  return key;
}

// A certificate for CN=`common_name` and `key`, signed by `issuer` (nullptr: self-signed).
ossl::Certificate new_certificate(const std::string& common_name, EVP_PKEY* key, X509* issuer, EVP_PKEY* issuer_key,
                                  bool is_ca, const Validity& validity) {
  ossl::Certificate certificate(X509_new());
  if (!certificate || X509_set_version(certificate.get(), 2) != 1) openssl_failed("make a certificate");
  std::unique_ptr<BIGNUM, decltype(&BN_free)> serial(BN_new(), BN_free);
  if (!serial || BN_rand(serial.get(), 159, BN_RAND_TOP_ANY, BN_RAND_BOTTOM_ANY) != 1 ||
      BN_to_ASN1_INTEGER(serial.get(), X509_get_serialNumber(certificate.get())) == nullptr) {
    openssl_failed("draw a serial number");
  }
  X509_NAME* subject = X509_get_subject_name(certificate.get());
  if (X509_NAME_add_entry_by_txt(subject, "CN", MBSTRING_UTF8,
                                 reinterpret_cast<const unsigned char*>(common_name.c_str()), -1, -1, 0) != 1) {
    openssl_failed("name the certificate CN=" + common_name);
  }
  X509_set_issuer_name(certificate.get(), issuer ? X509_get_subject_name(issuer) : subject);
  if (!ASN1_TIME_set(X509_getm_notBefore(certificate.get()), std::chrono::system_clock::to_time_t(validity.not_before)) ||
      !ASN1_TIME_set(X509_getm_notAfter(certificate.get()), std::chrono::system_clock::to_time_t(validity.not_after)) ||
      X509_set_pubkey(certificate.get(), key) != 1) {
    openssl_failed("set the certificate's validity and key");
  }
  X509V3_CTX context;
  X509V3_set_ctx_nodb(&context);
  X509V3_set_ctx(&context, issuer ? issuer : certificate.get(), certificate.get(), nullptr, nullptr, 0);
  X509_EXTENSION* constraints =
      X509V3_EXT_conf_nid(nullptr, &context, NID_basic_constraints, is_ca ? "critical,CA:TRUE,pathlen:1" : "CA:FALSE");
  if (constraints == nullptr) openssl_failed("make the basicConstraints extension");
  const int added = X509_add_ext(certificate.get(), constraints, -1);
  X509_EXTENSION_free(constraints);
  if (added != 1 || X509_sign(certificate.get(), issuer_key ? issuer_key : key, EVP_sha256()) == 0) {
    openssl_failed("sign the certificate CN=" + common_name);
  }
  return certificate;
}

// `content` signed as S/MIME (detached, text), what DDS Security reads as *.p7s.
void write_signed(const std::string& content, const fs::path& signed_path, const std::string& keystore) {
  const ossl::Certificate ca = ossl::read_certificate((public_dir(keystore) / "permissions_ca.cert.pem").string());
  const ossl::Key ca_key = ossl::read_private_key((private_dir(keystore) / "permissions_ca.key.pem").string());
  const int flags = PKCS7_DETACHED | PKCS7_TEXT;
  ossl::Bio data(BIO_new_mem_buf(content.data(), static_cast<int>(content.size())));
  ossl::Pkcs7 signature(PKCS7_sign(ca.get(), ca_key.get(), nullptr, data.get(), flags));
  if (!signature) openssl_failed("sign " + signed_path.string());
  ossl::Bio data_again(BIO_new_mem_buf(content.data(), static_cast<int>(content.size())));
  ossl::Bio out(BIO_new(BIO_s_mem()));
  if (SMIME_write_PKCS7(out.get(), signature.get(), data_again.get(), flags) != 1) {
    openssl_failed("write " + signed_path.string());
  }
  write_file(signed_path, text_of(out.get()));
}

std::string iso_time(const ASN1_TIME* time) {
  std::tm parts{};
  if (ASN1_TIME_to_tm(time, &parts) != 1) openssl_failed("read a certificate's validity");
  char text[32];
  std::strftime(text, sizeof(text), "%Y-%m-%dT%H:%M:%S", &parts);
  return text;
}

// permissions.xml and .p7s for an enclave whose certificate exists: valid as long as it is.
void write_permissions(const std::string& keystore, const fs::path& directory, const EnclavePermissions& permissions) {
  const fs::path cert_path = directory / "cert.pem";
  if (!fs::exists(cert_path)) {
    throw KeystoreError("enclave '" + permissions.enclave + "' has no " + cert_path.string() +
                        " (make it with `rtgnav security create_enclave " + keystore + " " + permissions.enclave + "`)");
  }
  const ossl::Certificate certificate = ossl::read_certificate(cert_path.string());
  const std::string document = permissions_document(permissions, domain_id(), iso_time(X509_get0_notBefore(certificate.get())),
                                                    iso_time(X509_get0_notAfter(certificate.get())));
  write_file(directory / "permissions.xml", document);
  write_signed(document, directory / "permissions.p7s", keystore);
}

}  // namespace

void create_keystore(const std::string& keystore) {
  if (is_keystore(keystore)) throw KeystoreError("'" + keystore + "' is already a keystore");
  for (const fs::path& directory : {public_dir(keystore), private_dir(keystore), enclaves_dir(keystore)}) {
    fs::create_directories(directory);
  }
  // One CA serves as both the identity CA and the permissions CA, as in SROS2.
  const ossl::Key key = new_key();
  const ossl::Certificate ca = new_certificate(kCommonName, key.get(), nullptr, nullptr, true, Validity{});
  write_file(private_dir(keystore) / "ca.key.pem", pem_of(key.get()), /*secret=*/true);
  write_file(public_dir(keystore) / "ca.cert.pem", pem_of(ca.get()));
  for (const char* role : {"identity_ca", "permissions_ca"}) {
    link(public_dir(keystore) / "ca.cert.pem", public_dir(keystore) / (std::string(role) + ".cert.pem"));
    link(private_dir(keystore) / "ca.key.pem", private_dir(keystore) / (std::string(role) + ".key.pem"));
  }
  const std::string governance = governance_document(domain_id());
  write_file(enclaves_dir(keystore) / "governance.xml", governance);
  write_signed(governance, enclaves_dir(keystore) / "governance.p7s", keystore);
}

void create_enclave(const std::string& keystore, const std::string& enclave, const Validity& validity) {
  require_keystore(keystore);
  const fs::path directory = enclave_dir(keystore, enclave);
  fs::create_directories(directory);
  for (const char* ca : {"identity_ca.cert.pem", "permissions_ca.cert.pem"}) {
    link(public_dir(keystore) / ca, directory / ca);
  }
  link(enclaves_dir(keystore) / "governance.p7s", directory / "governance.p7s");
  if (!fs::exists(directory / "cert.pem") || !fs::exists(directory / "key.pem")) {
    const ossl::Certificate ca = ossl::read_certificate((public_dir(keystore) / "identity_ca.cert.pem").string());
    const ossl::Key ca_key = ossl::read_private_key((private_dir(keystore) / "identity_ca.key.pem").string());
    const ossl::Key key = new_key();
    const ossl::Certificate certificate = new_certificate(enclave, key.get(), ca.get(), ca_key.get(), false, validity);
    write_file(directory / "key.pem", pem_of(key.get()), /*secret=*/true);
    write_file(directory / "cert.pem", pem_of(certificate.get()));
  }
  write_permissions(keystore, directory, allow_everything(enclave));
}

void create_permission(const std::string& keystore, const std::string& enclave, const std::string& policy_file) {
  require_keystore(keystore);
  write_permissions(keystore, enclave_dir(keystore, enclave), enclave_policy(policy_file, enclave));
}

void generate_artifacts(const std::string& keystore, const std::vector<std::string>& policy_files,
                        const std::vector<std::string>& enclaves) {
  if (!is_keystore(keystore)) create_keystore(keystore);
  for (const std::string& enclave : enclaves) create_enclave(keystore, enclave);
  for (const std::string& policy_file : policy_files) {
    for (const EnclavePermissions& permissions : read_policy(policy_file)) {
      create_enclave(keystore, permissions.enclave);
      write_permissions(keystore, enclave_dir(keystore, permissions.enclave), permissions);
    }
  }
}

std::vector<std::string> list_enclaves(const std::string& keystore) {
  require_keystore(keystore);
  std::vector<std::string> enclaves;
  const fs::path root = enclaves_dir(keystore);
  for (const auto& entry : fs::recursive_directory_iterator(root)) {
    if (entry.path().filename() == "key.pem") {
      const std::string relative = fs::relative(entry.path().parent_path(), root).generic_string();
      enclaves.push_back(relative == "." ? "/" : "/" + relative);
    }
  }
  std::sort(enclaves.begin(), enclaves.end());
  return enclaves;
}

}  // namespace rtgnav_tools::security
