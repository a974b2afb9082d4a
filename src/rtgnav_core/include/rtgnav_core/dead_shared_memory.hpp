// The shared memory Fast DDS participants that died left behind. A participant that ends
// normally removes its files from /dev/shm; one killed (SIGKILL, a crash) leaves them, and
// Fast DDS 2.9 does not remove them when participants start again: its 549 KB segment, its
// ports with their mutexes. A live participant that had read from the dead one removes its
// segment; one no one read from stays until the machine reboots (here, after some hundred
// test runs killing processes: 170 segments, 93 MB). `rtgnav launch` removes them after a
// process it supervises died, as `fastdds shm clean` (Debian's fastdds-tools) would.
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
// _el lock; fastrtps_port<N> with its _el or _sl lock and sem.fastrtps_port<N>_mutex) whose
// lock no process holds (flock: the kernel lets go of it when its owner dies), that no live
// process this one can see maps (/proc/<pid>/maps: writers keep a dead reader's port mapped,
// and fresh_participant_id.hpp steers respawns off such ports) and that is older than
// `min_age` (a participant starting now has made its files but not yet locked them). Sets
// without a lock (a port a writer made for a reader that was gone, a data-sharing segment)
// are kept: nothing says their owner is gone. Done under rtgnav's participant-id lock, so no
// rtgnav participant opens a port meanwhile.
RemovedSharedMemory remove_dead_shared_memory(const std::string& directory = "/dev/shm",
                                              std::chrono::seconds min_age = std::chrono::seconds(2));

}  // namespace rtgnav
