#include "report_command.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>

namespace rtgnav_tools {

namespace {

// The script beside this executable's install: <prefix>/bin/rtgnav -> <prefix>/share/rtgnav_tools/.
std::filesystem::path report_script() {
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe");
  return exe.parent_path().parent_path() / "share" / "rtgnav_tools" / "rtgnav_report.py";
}

}  // namespace

int report_command(const std::string& out_dir, const std::string& script_path) {
  const std::filesystem::path script = script_path.empty() ? report_script() : std::filesystem::path(script_path);
  if (!std::filesystem::exists(script)) {
    std::fprintf(stderr, "rtgnav report: %s is missing (is rtgnav_tools installed?)\n", script.c_str());
    return 1;
  }
  std::fflush(nullptr);
  const pid_t child = fork();
  if (child == 0) {
    execl("/usr/bin/python3", "python3", script.c_str(), out_dir.c_str(), static_cast<char*>(nullptr));
    std::perror("rtgnav report: /usr/bin/python3");
    _exit(127);
  }
  int status = 0;
  if (child < 0 || waitpid(child, &status, 0) < 0) {
    std::perror("rtgnav report");
    return 1;
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : 1;
}

}  // namespace rtgnav_tools
