#include "rtgnav_core/dead_shared_memory.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <filesystem>
#include <map>
#include <regex>

#include "fresh_participant_id.hpp"
#include "mapped_files.hpp"

namespace rtgnav {
namespace {

namespace fs = std::filesystem;

// Can the lock be taken now (no live process holds it)? Taken and let go at once.
bool lock_free(const fs::path& path) {
  const int fd = open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return false;
  const bool free = flock(fd, LOCK_EX | LOCK_NB) == 0;
  close(fd);  // releases it
  return free;
}

// The set a file belongs to: the segment or port it is, or is the lock or mutex of ("" for
// anything else).
std::string set_of(const std::string& name) {
  static const std::regex segment("^(fastrtps_[0-9a-f]{16})(_el|_sl)?$");
  static const std::regex port("^(?:sem\\.)?(fastrtps_port[0-9]+)(_el|_sl|_mutex)?$");
  std::smatch match;
  if (std::regex_match(name, match, segment) || std::regex_match(name, match, port)) return match[1];
  return "";
}

bool is_lock(const std::string& name) {
  return name.size() > 3 && (name.compare(name.size() - 3, 3, "_el") == 0 || name.compare(name.size() - 3, 3, "_sl") == 0);
}

}  // namespace

RemovedSharedMemory remove_dead_shared_memory(const std::string& directory, std::chrono::seconds min_age) {
  const ParticipantIdLock no_participant_starts(directory.c_str());
  const std::set<std::string> mapped = files_mapped_under(directory);
  RemovedSharedMemory removed;
  std::map<std::string, std::vector<std::string>> sets;
  std::error_code error;
  for (const auto& entry : fs::directory_iterator(directory, error)) {
    const std::string name = entry.path().filename().string();
    const std::string set = set_of(name);
    if (!set.empty()) sets[set].push_back(name);
  }
  const auto now = fs::file_time_type::clock::now();
  for (const auto& [set, names] : sets) {
    bool dead = true, has_a_lock = false;
    for (const std::string& name : names) {
      const fs::path path = fs::path(directory) / name;
      std::error_code ignored;
      const auto written = fs::last_write_time(path, ignored);
      if (ignored || now - written < min_age) dead = false;
      if (mapped.count(path.string())) dead = false;
      if (is_lock(name)) {
        has_a_lock = true;
        if (!lock_free(path)) dead = false;
      }
    }
    // Without a lock nothing says its owner is gone: a process this one cannot see (another
    // PID namespace sharing /dev/shm, another user's) may map it.
    if (!dead || !has_a_lock) continue;
    for (const std::string& name : names) {
      const fs::path path = fs::path(directory) / name;
      std::error_code failed;
      const std::uintmax_t bytes = fs::file_size(path, failed);
      if (fs::remove(path, failed)) {
        removed.files.push_back(name);
        if (bytes != static_cast<std::uintmax_t>(-1)) removed.bytes += bytes;
      }
    }
  }
  return removed;
}

}  // namespace rtgnav
