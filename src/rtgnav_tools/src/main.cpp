// rtgnav: the project's command, one executable with subcommands.
//   rtgnav bench perception [--json] [--scans N]
#include <cstdio>
#include <string>
#include <vector>

#include "bench_perception.hpp"

namespace {

int usage(int code) {
  std::fprintf(code == 0 ? stdout : stderr,
               "usage: rtgnav <command> [options]\n"
               "commands:\n"
               "  bench perception [--json] [--scans N]   time the perception pipeline per scan\n");
  return code;
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || args[0] == "-h" || args[0] == "--help") return usage(args.empty() ? 2 : 0);
  if (args[0] == "bench") {
    if (args.size() < 2) return usage(2);
    if (args[1] == "perception") return rtgnav_tools::bench_perception({args.begin() + 2, args.end()});
    std::fprintf(stderr, "rtgnav bench: unknown benchmark '%s' (known: perception)\n", args[1].c_str());
    return 2;
  }
  std::fprintf(stderr, "rtgnav: unknown command '%s'\n", args[0].c_str());
  return usage(2);
}
