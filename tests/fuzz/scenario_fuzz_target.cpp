// libFuzzer target: scenario files (config/scenarios/, ../shared/scenario-reference.yaml),
// read into the mission's world: the terrain, the rover and its power, start and goal.
#include "scenario_world.hpp"
#include "text_file_fuzzing.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  rtgnav_fuzz::read_as_file("scenario.yaml", data, size, rtgnav_tools::load_scenario_world);
  return 0;
}
