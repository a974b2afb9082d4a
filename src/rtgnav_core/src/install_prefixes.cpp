#include "rtgnav_core/install_prefixes.hpp"

#include <cstdlib>
#include <filesystem>
#include <set>
#include <sstream>

namespace rtgnav {

std::vector<std::string> install_prefixes(const char* own_variable) {
  std::vector<std::string> prefixes;
  std::set<std::string> seen;
  for (const char* variable : {own_variable, "AMENT_PREFIX_PATH", "CMAKE_PREFIX_PATH"}) {
    const char* value = variable == nullptr ? nullptr : std::getenv(variable);
    if (value == nullptr) continue;
    std::stringstream stream(value);
    std::string prefix;
    while (std::getline(stream, prefix, ':')) {
      if (!prefix.empty() && seen.insert(prefix).second) prefixes.push_back(prefix);
    }
  }
  return prefixes;
}

std::string find_package_prefix(const std::string& package) {
  for (const auto& prefix : install_prefixes(nullptr)) {
    if (std::filesystem::exists(std::filesystem::path(prefix) / "share" / package / "package.xml")) return prefix;
  }
  return "";
}

}  // namespace rtgnav
