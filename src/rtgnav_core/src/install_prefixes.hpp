// The install prefixes to search for installed files (component indexes, message
// definitions): a variable of our own first, then AMENT_PREFIX_PATH and CMAKE_PREFIX_PATH,
// each a ':'-separated list; duplicates dropped, order kept. Internal header.
#pragma once

#include <string>
#include <vector>

namespace rtgnav {

std::vector<std::string> install_prefixes(const char* own_variable);

}  // namespace rtgnav
