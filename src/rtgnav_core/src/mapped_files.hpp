// The files under a directory that live processes have mapped, read from /proc/<pid>/maps:
// how rtgnav tells a Fast DDS shared-memory file still in use from one a dead participant
// left (fresh_participant_id.cpp, dead_shared_memory.cpp).
#pragma once

#include <set>
#include <string>

namespace rtgnav {

struct MappedFiles {
  std::set<std::string> paths;   // "<directory>/<name>" as /proc/<pid>/maps shows them
  bool every_process_read = true;  // false: some process's maps could not be read (another user's)
};

MappedFiles files_mapped_under(const std::string& directory);

}  // namespace rtgnav
