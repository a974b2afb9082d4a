// `rtgnav bench endurance SCENARIO.yaml [--sim-hours H] [--json]`: the mission's graph
// composed in one process (as `rtgnav mission`, deterministic) driving back and forth
// between the scenario's start and goal for H hours of simulated time. It reports the
// process's resident memory along the way (the first sample after a minute's warm-up and
// the last) and checks power_budget's books against every /power/measured sample: each one
// published is taken, none dropped, and the energy it booked equals the samples' own sum.
#pragma once

#include <string>

namespace rtgnav_tools {

struct EnduranceOptions {
  std::string scenario;
  double sim_hours = 2.0;
  bool json = false;
  double rss_period_s = 600.0;    // simulated seconds between memory samples
  double leg_timeout_s = 300.0;   // a waypoint not reached in this long: on to the next, and the run fails
};

// 0: every waypoint reached and every sample booked; 3: a waypoint not reached or a sample
// lost; 2: bad input.
int bench_endurance(const EnduranceOptions& options);

}  // namespace rtgnav_tools
