// The files under a directory that live processes have mapped, read from every
// /proc/<pid>/maps this process may read (its own user's, or all as root): how rtgnav tells a
// Fast DDS shared-memory file still in use from one a dead participant left
// (fresh_participant_id.cpp, dead_shared_memory.cpp).
#pragma once

#include <set>
#include <string>

namespace rtgnav {

// "<directory>/<name>" as /proc/<pid>/maps shows them.
std::set<std::string> files_mapped_under(const std::string& directory);

}  // namespace rtgnav
