// Helpers for tests that run processes: loopback-only DDS on a domain of the test's own,
// and child processes whose output the test reads. Header-only and free of rtgnav_core,
// so rtgnav_core's own tests include it from the source tree.
#pragma once

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace rtgnav_test {

// Every participant a test starts stays on loopback (UDP 127.0.0.1 + shared memory), on a
// domain no other test process uses at the same time.
inline int isolate_dds() {
  setenv("ROS_LOCALHOST_ONLY", "1", 1);
  setenv("ROS_AUTOMATIC_DISCOVERY_RANGE", "LOCALHOST", 1);
  const int domain = 1 + static_cast<int>(getpid() % 200);
  setenv("ROS_DOMAIN_ID", std::to_string(domain).c_str(), 1);
  return domain;
}

// What a shell command prints on stdout (for a failure's diagnosis).
inline std::string output_of(const std::string& command) {
  std::string text;
  if (std::FILE* pipe = popen(command.c_str(), "r")) {
    char buffer[4096];
    for (size_t n; (n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0;) text.append(buffer, n);
    pclose(pipe);
  }
  return text;
}

// Polls `condition` every 10 ms until it holds or `timeout` passes.
template <typename Condition>
bool wait_until(Condition condition, std::chrono::milliseconds timeout = std::chrono::seconds(10)) {
  const auto end = std::chrono::steady_clock::now() + timeout;
  while (!condition()) {
    if (std::chrono::steady_clock::now() > end) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return true;
}

// A child process with stdout and stderr in a file; interrupted and reaped on destruction.
class ChildProcess {
 public:
  ChildProcess(const std::string& program, const std::vector<std::string>& args,
               const std::vector<std::pair<std::string, std::string>>& env = {},
               const std::vector<std::string>& unset_env = {}) {
    char path[] = "/tmp/rtgnav_child_XXXXXX";
    const int fd = mkstemp(path);
    if (fd < 0) throw std::runtime_error("mkstemp failed");
    output_path_ = path;
    pid_ = fork();
    if (pid_ == 0) {
      dup2(fd, STDOUT_FILENO);
      dup2(fd, STDERR_FILENO);
      for (const auto& [name, value] : env) setenv(name.c_str(), value.c_str(), 1);
      for (const auto& name : unset_env) unsetenv(name.c_str());
      std::vector<char*> argv = {const_cast<char*>(program.c_str())};
      for (const auto& arg : args) argv.push_back(const_cast<char*>(arg.c_str()));
      argv.push_back(nullptr);
      execv(program.c_str(), argv.data());
      _exit(127);
    }
    close(fd);
  }
  ~ChildProcess() {
    if (pid_ > 0 && !exited_) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
    }
    unlink(output_path_.c_str());
  }

  // Sends SIGINT and waits for the exit; returns the exit status (-1 when it had to be killed).
  int interrupt(std::chrono::milliseconds grace = std::chrono::seconds(5)) {
    kill(pid_, SIGINT);
    if (const auto status = reaped_within(grace)) return *status;
    kill(pid_, SIGKILL);
    waitpid(pid_, nullptr, 0);
    exited_ = true;
    return -1;
  }

  // Waits for the child to exit by itself; its exit status, or -1 (killed) after the timeout.
  int wait_for_exit(std::chrono::milliseconds timeout = std::chrono::seconds(30)) {
    if (const auto status = reaped_within(timeout)) return *status;
    return interrupt();
  }

  pid_t pid() const { return pid_; }

  // Sends `signal` (SIGKILL: a crash) and reaps the child.
  void kill_and_reap(int signal) {
    kill(pid_, signal);
    waitpid(pid_, nullptr, 0);
    exited_ = true;
  }

  std::string output() const {
    std::ifstream in(output_path_);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
  }

 private:
  // The exit status (-1 for a signal) once the child has exited, if it does within `timeout`.
  std::optional<int> reaped_within(std::chrono::milliseconds timeout) {
    const auto end = std::chrono::steady_clock::now() + timeout;
    int status = 0;
    while (std::chrono::steady_clock::now() < end) {
      if (waitpid(pid_, &status, WNOHANG) == pid_) {
        exited_ = true;
        return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return std::nullopt;
  }

  pid_t pid_ = -1;
  bool exited_ = false;
  std::string output_path_;
};

}  // namespace rtgnav_test
