#pragma once

#include <string>
#include <vector>

namespace rtgnav_tools {

// `rtgnav security VERB ...`, as `ros2 security`:
//   create_keystore DIR | create_enclave DIR /name | create_permission DIR /name POLICY.xml
//   | generate_artifacts -k DIR [-p POLICY.xml ...] [-e /name ...] | list_enclaves DIR
struct SecurityCommandOptions {
  std::string verb;
  std::string keystore, enclave, policy_file;
  std::vector<std::string> policy_files, enclaves;  // generate_artifacts
};

// Returns the exit code: 0, or 1 with the error on stderr.
int security_command(const SecurityCommandOptions& options);

}  // namespace rtgnav_tools
