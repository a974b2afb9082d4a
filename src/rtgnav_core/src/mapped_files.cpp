#include "mapped_files.hpp"

#include <filesystem>
#include <fstream>

namespace rtgnav {

MappedFiles files_mapped_under(const std::string& directory) {
  MappedFiles mapped;
  const std::string prefix = directory + "/";
  std::error_code error;
  for (const auto& entry : std::filesystem::directory_iterator("/proc", error)) {
    const std::string pid = entry.path().filename().string();
    if (pid.empty() || pid.find_first_not_of("0123456789") != std::string::npos) continue;
    std::ifstream maps(entry.path() / "maps");
    if (!maps) {
      // Gone meanwhile, or another user's (unreadable unless root): only the second matters.
      std::error_code gone;
      if (std::filesystem::exists(entry.path(), gone)) mapped.every_process_read = false;
      continue;
    }
    for (std::string line; std::getline(maps, line);) {
      const size_t at = line.find(prefix);
      if (at == std::string::npos) continue;
      std::string path = line.substr(at);
      const size_t deleted = path.rfind(" (deleted)");
      if (deleted != std::string::npos) path.erase(deleted);
      mapped.paths.insert(path);
    }
  }
  return mapped;
}

}  // namespace rtgnav
