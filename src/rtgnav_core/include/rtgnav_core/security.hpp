// DDS Security the way ROS 2 (rcl + rmw_fastrtps) sets it up, from the environment:
//   ROS_SECURITY_ENABLE=true              security on (any other value: off)
//   ROS_SECURITY_STRATEGY=Enforce         a missing enclave is an error; otherwise
//                                         (Permissive) the participant runs unsecured
//   ROS_SECURITY_KEYSTORE=DIR             an SROS2 keystore
//   ROS_SECURITY_ENCLAVE_OVERRIDE=/name   the enclave, over --ros-args --enclave (default "/")
// The enclave's directory is KEYSTORE/enclaves/<name> and holds the six files rmw_fastrtps
// reads: identity_ca.cert.pem, cert.pem, key.pem, permissions_ca.cert.pem, governance.p7s,
// permissions.p7s. They are checked with OpenSSL before Fast DDS sees them, so a bad file
// is an error naming it (Fast DDS only logs "authentication failed").
#pragma once

#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace rtgnav {

// A security set-up that cannot run: names the variable, directory or file at fault.
struct SecurityError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct SecuritySettings {
  bool enabled = false;             // ROS_SECURITY_ENABLE=true
  bool enforce = false;             // ROS_SECURITY_STRATEGY=Enforce
  std::string keystore;             // ROS_SECURITY_KEYSTORE
  std::string enclave = "/";        // the enclave's name
  std::string enclave_directory;    // keystore/enclaves/<name>
};

// What ROS 2's rcl reads; `enclave_argument` is --ros-args --enclave ("" : not given).
SecuritySettings security_settings_from_environment(const std::string& enclave_argument);

// The participant's security, resolved: `properties` empty means unsecured (security off,
// or Permissive without an enclave: then `warning` says why). Throws SecurityError when
// Enforce finds no enclave, or when an enclave's files are there but not valid.
struct ParticipantSecurity {
  std::vector<std::pair<std::string, std::string>> properties;  // Fast DDS dds.sec.* properties
  std::string warning;
};
ParticipantSecurity participant_security(const SecuritySettings& settings);

// The six files of an enclave directory, in rmw_fastrtps's order.
const std::vector<std::string>& enclave_file_names();

// Checks an enclave's files with OpenSSL: cert.pem issued by identity_ca.cert.pem and valid
// now, key.pem its key, governance.p7s and permissions.p7s signed by permissions_ca.cert.pem.
// Throws SecurityError naming the file and what is wrong with it.
void validate_enclave_files(const std::string& enclave_directory);

}  // namespace rtgnav
