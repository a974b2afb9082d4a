// For the fuzz targets of rtgnav's YAML readers, which read files: each input is written
// to one file (in a directory of this process's own), and whatever the reader throws must
// name that file, or begin with the path of another it read (a launch file's include), as
// every rtgnav error about a file does. An error that does not, or an exception that is
// not a std::exception, aborts: libFuzzer keeps the input.
#pragma once

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <string>

namespace rtgnav_fuzz {

// <temp>/rtgnav_fuzz_<pid>/<name>, the directory made on first use.
inline std::string input_path(const char* name) {
  static const std::filesystem::path dir = [] {
    const auto made = std::filesystem::temp_directory_path() / ("rtgnav_fuzz_" + std::to_string(getpid()));
    std::filesystem::create_directories(made);
    return made;
  }();
  return (dir / name).string();
}

// Writes the input to input_path(name) and calls read(path); a thrown error must name it.
template <typename Read>
void read_as_file(const char* name, const uint8_t* data, size_t size, Read read) {
  const std::string path = input_path(name);
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), std::streamsize(size));
  }
  try {
    read(path);
  } catch (const std::exception& error) {
    const std::string what = error.what();
    const bool names_another_file = !what.empty() && what[0] == '/' && what.find(": ") != std::string::npos;
    if (what.find(path) == std::string::npos && !names_another_file) {
      std::fprintf(stderr, "an error that does not name the file %s: %s\n", path.c_str(), error.what());
      std::abort();
    }
  }
}

}  // namespace rtgnav_fuzz
