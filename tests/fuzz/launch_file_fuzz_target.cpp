// libFuzzer target: rtgnav's launch files (ROS 2's YAML launch format, the subset).
#include <filesystem>

#include "launch_file.hpp"
#include "text_file_fuzzing.hpp"

namespace {
const char* const kInput = "fuzzed.launch.yaml";
}

// The shipped launch files beside the input: its includes of them resolve and are read too.
extern "C" int LLVMFuzzerInitialize(int*, char***) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(rtgnav_fuzz::input_path(kInput)).parent_path();
  for (const auto& entry : fs::directory_iterator(RTGNAV_LAUNCH_DIR)) {
    const std::string name = entry.path().filename().string();
    if (name.size() > 12 && name.compare(name.size() - 12, 12, ".launch.yaml") == 0) {
      fs::copy_file(entry.path(), dir / name, fs::copy_options::overwrite_existing);
    }
  }
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  rtgnav_fuzz::read_as_file(kInput, data, size, [](const std::string& path) {
    rtgnav_tools::load_launch_file(path, {{"rover", "true"}});
  });
  return 0;
}
