#include "mapped_files.hpp"

#include <filesystem>
#include <fstream>

namespace rtgnav {

std::set<std::string> files_mapped_under(const std::string& directory) {
  std::set<std::string> mapped;
  const std::string prefix = directory + "/";
  std::error_code error;
  for (const auto& entry : std::filesystem::directory_iterator("/proc", error)) {
    const std::string pid = entry.path().filename().string();
    if (pid.empty() || pid.find_first_not_of("0123456789") != std::string::npos) continue;
    std::ifstream maps(entry.path() / "maps");  // unreadable: gone meanwhile, or another user's
    for (std::string line; std::getline(maps, line);) {
      const size_t at = line.find(prefix);
      if (at == std::string::npos) continue;
      std::string path = line.substr(at);
      const size_t deleted = path.rfind(" (deleted)");
      if (deleted != std::string::npos) path.erase(deleted);
      mapped.insert(path);
    }
  }
  return mapped;
}

}  // namespace rtgnav
