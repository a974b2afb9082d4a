#include "security_command.hpp"

#include <cstdio>
#include <exception>

#include "keystore.hpp"

namespace rtgnav_tools {

int security_command(const SecurityCommandOptions& options) {
  namespace sec = security;
  try {
    if (options.verb == "create_keystore") {
      sec::create_keystore(options.keystore);
      std::printf("keystore created in %s\n", options.keystore.c_str());
    } else if (options.verb == "create_enclave") {
      sec::create_enclave(options.keystore, options.enclave);
      std::printf("enclave %s created in %s (permissions: everything)\n", options.enclave.c_str(), options.keystore.c_str());
    } else if (options.verb == "create_permission") {
      sec::create_permission(options.keystore, options.enclave, options.policy_file);
      std::printf("permissions of %s written from %s\n", options.enclave.c_str(), options.policy_file.c_str());
    } else if (options.verb == "generate_artifacts") {
      sec::generate_artifacts(options.keystore, options.policy_files, options.enclaves);
      for (const std::string& enclave : sec::list_enclaves(options.keystore)) std::printf("%s\n", enclave.c_str());
    } else if (options.verb == "list_enclaves") {
      for (const std::string& enclave : sec::list_enclaves(options.keystore)) std::printf("%s\n", enclave.c_str());
    } else {
      std::fprintf(stderr, "rtgnav security: unknown verb '%s'\n", options.verb.c_str());
      return 1;
    }
  } catch (const std::exception& error) {
    std::fprintf(stderr, "rtgnav security %s: %s\n", options.verb.c_str(), error.what());
    return 1;
  }
  return 0;
}

}  // namespace rtgnav_tools
