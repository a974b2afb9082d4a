// remove_dead_shared_memory's judgement with the mapped files given (tests: as seen by a
// process that could read every /proc/<pid>/maps and by one that could not).
#pragma once

#include "mapped_files.hpp"
#include "rtgnav_core/dead_shared_memory.hpp"

namespace rtgnav {

RemovedSharedMemory remove_dead_shared_memory(const std::string& directory, std::chrono::seconds min_age,
                                              const MappedFiles& mapped);

}  // namespace rtgnav
