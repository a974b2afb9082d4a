// The shared memory Fast DDS participants that died left behind. A participant that ends
// normally removes its files from /dev/shm; one killed (SIGKILL, a crash) leaves them for
// good, and Fast DDS 2.9 does not remove them when participants start again: its 549 KB
// segment, its ports with their mutexes and locks, its writers' data-sharing segments.
// Each respawn of a component would leave another half megabyte of RAM taken until the
// machine reboots (here, after some hundred test runs killing components: 170 segments,
// 93 MB in all). `fastdds shm clean` (Debian's fastdds-tools) removes the segments and
// ports whose lock no live process holds; `rtgnav launch` does so itself after a process
// it supervises died, and also removes the files no lock guards (ports a writer made for a
// reader that was gone, data-sharing segments) once no live process maps them.
#pragma once

#include <chrono>
#include <cstdint>
#include <string>
#include <vector>

namespace rtgnav {

struct RemovedSharedMemory {
  std::vector<std::string> files;  // names within the directory
  std::uintmax_t bytes = 0;
};

// Removes, from `directory`, each Fast DDS shared-memory file set (fastrtps_<16 hex> with its
// _el lock; fastrtps_port<N> with _el/_sl and sem.fastrtps_port<N>_mutex; fast_datasharing_*)
// that no live process maps (/proc/<pid>/maps), whose locks no process holds (flock) and
// that is older than `min_age` (a participant starting now has created its files but not yet
// mapped or locked them). Where some process's maps cannot be read (another user's, not
// root), only sets with a lock file are judged: their free lock says their owner is gone.
// Done under rtgnav's participant-id lock (fresh_participant_id.hpp), so no rtgnav
// participant opens a port meanwhile.
RemovedSharedMemory remove_dead_shared_memory(const std::string& directory = "/dev/shm",
                                              std::chrono::seconds min_age = std::chrono::seconds(2));

}  // namespace rtgnav
