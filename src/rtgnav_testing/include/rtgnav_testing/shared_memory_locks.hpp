// The Fast DDS segments a process owns, for tests of what a killed one leaves in /dev/shm.
#pragma once

#include <sys/stat.h>
#include <sys/types.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

namespace rtgnav_test {

// The /dev/shm segment locks (fastrtps_<16 hex>_el, each beside its segment) whose flock the
// process holds (/proc/locks: "1: FLOCK ADVISORY WRITE <pid> <major>:<minor>:<inode> ...").
// Its port locks are left out: the other participants' writers keep a dead reader's port mapped.
inline std::set<std::string> segment_locks_held_by(pid_t pid) {
  std::set<ino_t> inodes;
  std::ifstream locks("/proc/locks");
  for (std::string line; std::getline(locks, line);) {
    std::istringstream fields(line);
    std::string number, kind, advisory, mode, holder, device;
    fields >> number >> kind;
    if (kind == "->") fields >> kind;  // a waiter
    fields >> advisory >> mode >> holder >> device;
    if (kind != "FLOCK" || holder != std::to_string(pid) || device.rfind(':') == std::string::npos) continue;
    inodes.insert(static_cast<ino_t>(std::stoull(device.substr(device.rfind(':') + 1))));
  }
  std::set<std::string> names;
  std::error_code error;
  for (const auto& entry : std::filesystem::directory_iterator("/dev/shm", error)) {
    const std::string name = entry.path().filename();
    const bool segment_lock = name.size() == 9 + 16 + 3 && name.rfind("fastrtps_", 0) == 0 &&
                              name.find_first_not_of("0123456789abcdef", 9) == 25 && name.compare(25, 3, "_el") == 0;
    struct stat status {};
    if (segment_lock && stat(entry.path().c_str(), &status) == 0 && inodes.count(status.st_ino)) names.insert(name);
  }
  return names;
}

}  // namespace rtgnav_test
