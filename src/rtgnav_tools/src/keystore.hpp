// SROS2 keystores, made with OpenSSL, laid out file for file as `ros2 security` lays them out:
//
//   KEYSTORE/public/ca.cert.pem              the CA (ECDSA P-256, self-signed)
//   KEYSTORE/public/{identity,permissions}_ca.cert.pem -> ca.cert.pem
//   KEYSTORE/private/ca.key.pem              its key (and the two *_ca.key.pem -> ca.key.pem)
//   KEYSTORE/enclaves/governance.xml, governance.p7s (signed by the permissions CA)
//   KEYSTORE/enclaves/<enclave>/cert.pem, key.pem         the enclave's identity (CN=<enclave>)
//   KEYSTORE/enclaves/<enclave>/identity_ca.cert.pem, permissions_ca.cert.pem, governance.p7s
//                                                         symlinks to the keystore's
//   KEYSTORE/enclaves/<enclave>/permissions.xml, permissions.p7s
//
// The governance and permissions documents name the domain ROS_DOMAIN_ID (default 0), as
// SROS2's do. An enclave's existing key and certificate are kept: re-running create_enclave
// or generate_artifacts only re-writes its permissions.
#pragma once

#include <chrono>
#include <stdexcept>
#include <string>
#include <vector>

namespace rtgnav_tools::security {

struct KeystoreError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// A certificate's validity; by default from now for ten years (SROS2's choice).
struct Validity {
  std::chrono::system_clock::time_point not_before = std::chrono::system_clock::now();
  std::chrono::system_clock::time_point not_after = not_before + std::chrono::hours(24 * 3650);
};

// public/, private/, enclaves/, the CA and the signed governance; an error if `keystore` is one.
void create_keystore(const std::string& keystore);

// The enclave's key and certificate (when it has none) and permissions to use every topic,
// service and action until create_permission narrows them.
void create_enclave(const std::string& keystore, const std::string& enclave, const Validity& validity = {});

// The enclave's permissions from its <enclave> in the SROS2 policy file, signed.
void create_permission(const std::string& keystore, const std::string& enclave, const std::string& policy_file);

// A keystore (made if missing) with every enclave of the policy files (with those
// permissions) and of `enclaves` (with permission for everything).
void generate_artifacts(const std::string& keystore, const std::vector<std::string>& policy_files,
                        const std::vector<std::string>& enclaves);

// The enclaves of a keystore (directories holding key.pem), sorted.
std::vector<std::string> list_enclaves(const std::string& keystore);

}  // namespace rtgnav_tools::security
