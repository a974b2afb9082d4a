// Ipopt 3.11 times every step of every iteration (TimedTask::Start and End) with its
// CpuTime() and SysTime(), each a getrusage() system call: 14 % of the composed mission's
// main thread (perf, lunar_paper, energy planner), more than MUMPS's factorisations. Ipopt
// 3.14 can switch the statistics off (TimingStatistics::DisableTimes); 3.11 cannot, and
// Debian 12 has 3.11. rtgnav never reads them; its deadlines are its own steady_clock checks.
//
// libipopt calls both through its procedure linkage table, so these definitions, found
// first in the process's symbol lookup (this library comes before libipopt, which it
// links), are the ones it runs: the monotonic clock, which the vDSO reads without entering
// the kernel. Ipopt's "CPU time" (its statistics, max_cpu_time) is then the wall time of a
// solve, which is what a controller's deadline means anyway; its system time reads 0. (A
// program that names libipopt ahead of rtgnav's libraries at link time keeps Ipopt's own;
// tests in rtgnav_planner and rtgnav_nmpc count the reads in theirs.)
#include "rtgnav_planner/ipopt_clock.hpp"

#include <IpUtils.hpp>

#include <atomic>
#include <chrono>

namespace {
std::atomic<long> clock_reads{0};
}

namespace Ipopt {

Number CpuTime() {
  clock_reads.fetch_add(1, std::memory_order_relaxed);
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

Number SysTime() {
  clock_reads.fetch_add(1, std::memory_order_relaxed);
  return 0.0;
}

}  // namespace Ipopt

namespace rtgnav::planner {

long ipopt_clock_reads() { return clock_reads.load(std::memory_order_relaxed); }

}  // namespace rtgnav::planner
