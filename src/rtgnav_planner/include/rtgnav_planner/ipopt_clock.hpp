#pragma once

namespace rtgnav::planner {

/// How many times Ipopt has read its clocks in this process. ipopt_clock.cpp gives Ipopt
/// 3.11 a CPU clock read in user space in place of its getrusage() system calls; the tests
/// read this count to check that the replacement is the one libipopt calls.
long ipopt_clock_reads();

}  // namespace rtgnav::planner
