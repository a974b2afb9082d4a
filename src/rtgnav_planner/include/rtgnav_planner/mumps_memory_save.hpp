#pragma once

namespace rtgnav::planner {

/// How many times MUMPS has asked for the size of a save of its state in this process.
/// mumps_memory_save.cpp answers "nothing" in place of MUMPS 5.5's own computation; the
/// tests read this count to check that the replacement is the one libdmumps calls.
long mumps_memory_save_calls();

/// Whether those calls go on to MUMPS's own computation (off by default): for the tests that
/// compare solves with and without it, and for measuring what it costs. False when MUMPS's
/// own routine is not in the process (nothing then changes).
bool set_mumps_memory_save_computed(bool computed);

}  // namespace rtgnav::planner
