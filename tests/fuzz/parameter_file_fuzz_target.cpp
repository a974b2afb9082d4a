// libFuzzer target: rtgnav's parameter files (ROS 2's --params-file format, and the flat
// form of config/*.yaml), read by rtgnav_core/parameter_file.
#include "rtgnav_core/parameter_file.hpp"
#include "text_file_fuzzing.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  rtgnav_fuzz::read_as_file("params.yaml", data, size, [](const std::string& path) {
    rtgnav::parameters_for_node(rtgnav::load_parameter_file(path), "/ns/node");  // its node patterns too
  });
  rtgnav_fuzz::read_as_file("params.yaml", data, size, rtgnav::load_flat_yaml_file);
  return 0;
}
