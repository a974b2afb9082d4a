// Where installed packages are, as ament_index finds them: the install prefixes to search
// for installed files (component indexes, message definitions, launch files' packages).
#pragma once

#include <string>
#include <vector>

namespace rtgnav {

// A variable of our own first (nullptr: none), then AMENT_PREFIX_PATH and
// CMAKE_PREFIX_PATH, each a ':'-separated list; duplicates dropped, order kept.
std::vector<std::string> install_prefixes(const char* own_variable);

// The prefix holding share/<package>/package.xml (ament_index_cpp::get_package_prefix);
// "" when no prefix has it.
std::string find_package_prefix(const std::string& package);

}  // namespace rtgnav
