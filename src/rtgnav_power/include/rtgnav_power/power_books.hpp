// What the power budget must carry over a restart: the battery's charge and the running
// totals behind /power/status. power_budget writes them to a file as it goes and reads
// them back when it starts again (a respawn after a crash), instead of beginning from the
// configuration's soc0 with a battery it has not watched.
#pragma once

#include <stdexcept>
#include <string>

namespace rtgnav::power {

struct PowerBooks {
  double time_s = 0;  // of the last sample in the books
  double battery_energy_wh = 0;
  double battery_wasted_wh = 0, battery_unmet_wh = 0;
  double last_consumed_w = 0, last_available_w = 0;  // the last sample: it holds until the next
  double peak_consumed_w = 0;
  double energy_consumed_wh = 0, energy_available_wh = 0;
  double time_over_limit_s = 0;
  unsigned violation_count = 0;
  bool over_limit = false, hold_requested = false, warned_reserve = false;
};

struct BooksError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Written to a sibling temporary file and renamed over `path`: a reader (or a crash in the
// middle) sees the old books or the new ones, never half of either. Throws BooksError.
void save_power_books(const std::string& path, const PowerBooks& books);
// Every key required, each of its type; a BooksError names the file and the key.
PowerBooks load_power_books(const std::string& path);

}  // namespace rtgnav::power
