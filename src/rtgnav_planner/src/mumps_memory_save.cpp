// MUMPS 5.5 (Debian 12's, under Ipopt) ends every factorisation and every solve by working
// out how large a save of its whole state to disk (its JOB=7 save/restore) would be:
// DMUMPS_COMPUTE_MEMORY_SAVE walks the structure's ~220 members, matching their names as
// strings. On the ~180-row KKT systems of the NMPC that is a large share of each call: perf
// put it at up to 19 % of the lunar_paper baseline mission's main thread; answering it here
// took that mission 5.24-5.33 -> 4.72-4.83 s of wall time, the energy one 3.72-3.97 ->
// 3.59-3.72 s (docs/mission_speed.md).
// The result only fills informational outputs (RINFO(7:8), RINFOG(17:18), KEEP8(55:58));
// Ipopt never saves a MUMPS instance, and no control skips the computation.
//
// libdmumps calls the routine through its procedure linkage table, so this definition,
// found first in the process's symbol lookup (this library comes before libdmumps, which
// libipopt links), is the one it runs: sizes of 0, with no walk. As with ipopt_clock.cpp,
// a program that names libdmumps ahead of rtgnav's libraries keeps MUMPS's own; the tests
// count the calls here, and compare solves with MUMPS's own computation switched back on.
#include "rtgnav_planner/mumps_memory_save.hpp"

#include <dlfcn.h>

#include <atomic>
#include <cstdint>

namespace {

std::atomic<long> calls{0};
std::atomic<bool> computed{false};

using MemorySave = void (*)(void*, int64_t*, int64_t*);

// MUMPS's own routine, the next definition after this one.
MemorySave mumps_own() {
  static const MemorySave own =
      reinterpret_cast<MemorySave>(dlsym(RTLD_NEXT, "__dmumps_save_restore_MOD_dmumps_compute_memory_save"));
  return own;
}

}  // namespace

// SUBROUTINE DMUMPS_COMPUTE_MEMORY_SAVE(id, TOTAL_FILE_SIZE, TOTAL_STRUC_SIZE) of module
// DMUMPS_SAVE_RESTORE: the DMUMPS_STRUC and two INTEGER(8), all by reference.
extern "C" void __dmumps_save_restore_MOD_dmumps_compute_memory_save(void* id, int64_t* total_file_size,
                                                                     int64_t* total_struc_size) {
  calls.fetch_add(1, std::memory_order_relaxed);
  if (computed.load(std::memory_order_relaxed)) {
    if (const MemorySave own = mumps_own()) return own(id, total_file_size, total_struc_size);
  }
  *total_file_size = 0;
  *total_struc_size = 0;
}

namespace rtgnav::planner {

long mumps_memory_save_calls() { return calls.load(std::memory_order_relaxed); }

bool set_mumps_memory_save_computed(bool on) {
  if (on && mumps_own() == nullptr) return false;
  computed.store(on, std::memory_order_relaxed);
  return true;
}

}  // namespace rtgnav::planner
