#include "process_supervisor.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <optional>
#include <vector>

#include "rtgnav_core/dead_shared_memory.hpp"

namespace rtgnav_tools {
namespace {

using Clock = std::chrono::steady_clock;

// SIGINT / SIGTERM to the launcher, as a byte on a pipe the main loop polls.
int g_signal_pipe[2] = {-1, -1};
void on_signal(int) {
  const char byte = 1;
  [[maybe_unused]] const ssize_t written = write(g_signal_pipe[1], &byte, 1);
}

struct Child {
  const ProcessDescription* description;
  std::vector<std::string> argv;
  pid_t pid = -1;
  int output_fd = -1;
  std::string pending;  // output not yet ended by a newline
  bool running = false;
  std::optional<Clock::time_point> respawn_at;
};

void log(const char* level, const std::string& label, const std::string& message) {
  std::printf("[%s] [%s]: %s\n", level, label.c_str(), message.c_str());
  std::fflush(stdout);
}

enum class Output { Data, Nothing, Closed };

Output pump(Child& child);

// Prints what is in the child's pipe now (all of it: the child has ended).
void drain(Child& child) {
  while (child.output_fd >= 0 && pump(child) == Output::Data) {
  }
}

void start(Child& child) {
  if (child.output_fd >= 0) {  // a respawn: what the last instance left in its pipe first
    drain(child);
    if (child.output_fd >= 0) close(child.output_fd);
    child.output_fd = -1;
  }
  int fds[2];
  if (pipe2(fds, O_CLOEXEC) != 0) throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
  const pid_t parent = getpid();
  const pid_t pid = fork();
  if (pid == 0) {
    setpgid(0, 0);                      // the terminal's Ctrl-C goes to the launcher only
    prctl(PR_SET_PDEATHSIG, SIGTERM);   // and a launcher killed outright takes its children along
    if (getppid() != parent) _exit(1);
    dup2(fds[1], STDOUT_FILENO);
    dup2(fds[1], STDERR_FILENO);
    for (const auto& [name, value] : child.description->environment) setenv(name.c_str(), value.c_str(), 1);
    std::vector<char*> argv;
    for (auto& arg : child.argv) argv.push_back(arg.data());
    argv.push_back(nullptr);
    execv(argv[0], argv.data());
    std::fprintf(stderr, "cannot run %s: %s\n", argv[0], std::strerror(errno));
    _exit(127);
  }
  close(fds[1]);
  fcntl(fds[0], F_SETFL, O_NONBLOCK);  // a grandchild may hold the pipe open after its parent ended
  if (pid < 0) throw std::runtime_error(std::string("fork: ") + std::strerror(errno));
  child.pid = pid;
  child.output_fd = fds[0];
  child.running = true;
  child.respawn_at.reset();
  log("INFO", child.description->label, "process started with pid [" + std::to_string(pid) + "]");
}

// Prints what the child wrote, line by line with its label.
Output pump(Child& child) {
  char buffer[4096];
  const ssize_t count = read(child.output_fd, buffer, sizeof(buffer));
  if (count > 0) {
    child.pending.append(buffer, static_cast<size_t>(count));
    for (size_t end; (end = child.pending.find('\n')) != std::string::npos;) {
      std::printf("[%s] %s\n", child.description->label.c_str(), child.pending.substr(0, end).c_str());
      child.pending.erase(0, end + 1);
    }
    std::fflush(stdout);
    return Output::Data;
  }
  if (count < 0 && (errno == EAGAIN || errno == EINTR)) return Output::Nothing;
  if (!child.pending.empty()) std::printf("[%s] %s\n", child.description->label.c_str(), child.pending.c_str());
  child.pending.clear();
  close(child.output_fd);
  child.output_fd = -1;
  return Output::Closed;
}

class Supervisor {
 public:
  Supervisor(const LaunchDescription& launch, const SupervisorOptions& options) : options_(options) {
    for (const auto& description : launch.processes) {
      Child child;
      child.description = &description;
      child.argv.push_back(description.executable);
      child.argv.insert(child.argv.end(), description.arguments.begin(), description.arguments.end());
      if (!description.components.empty()) {
        const std::string path = options.run_dir + "/" + description.label + ".components.yaml";
        std::ofstream(path) << components_manifest(description.components);
        // Before any --ros-args (after a launch-prefix and the container's own args).
        const auto ros_args = std::find(child.argv.begin(), child.argv.end(), "--ros-args");
        child.argv.insert(ros_args, {"--components", path});
      }
      children_.push_back(std::move(child));
    }
  }

  int run() {
    remove_dead_shared_memory();  // what an earlier run's killed processes left
    for (auto& child : children_) start(child);
    while (!shutting_down_ && any_running_or_respawning()) step(std::chrono::milliseconds(100));
    if (shutting_down_) shut_down();
    remove_dead_shared_memory();  // of any it had to kill
    return exit_code_;
  }

 private:
  bool any_running_or_respawning() const {
    for (const auto& child : children_) {
      if (child.running || child.output_fd >= 0 || child.respawn_at) return true;
    }
    return false;
  }

  // Waits up to `timeout` for output or a signal, then reaps and respawns.
  void step(std::chrono::milliseconds timeout) {
    std::vector<pollfd> fds = {{g_signal_pipe[0], POLLIN, 0}};
    std::vector<Child*> owners = {nullptr};
    for (auto& child : children_) {
      if (child.output_fd >= 0) {
        fds.push_back({child.output_fd, POLLIN, 0});
        owners.push_back(&child);
      }
    }
    if (poll(fds.data(), fds.size(), static_cast<int>(timeout.count())) > 0) {
      if (fds[0].revents & POLLIN) {
        char byte;
        [[maybe_unused]] const ssize_t n = read(g_signal_pipe[0], &byte, 1);
        if (!shutting_down_) log("WARNING", "launch", "signal received: shutting down");
        shutting_down_ = true;
      }
      for (size_t i = 1; i < fds.size(); ++i) {
        if (fds[i].revents & (POLLIN | POLLHUP)) pump(*owners[i]);
      }
    }
    reap();
    for (auto& child : children_) {
      if (!shutting_down_ && child.respawn_at && Clock::now() >= *child.respawn_at) start(child);
    }
    // One sweep for every death due by now (a second death within the first's 3 s gets its own).
    const auto now = Clock::now();
    const auto due = std::remove_if(sweeps_at_.begin(), sweeps_at_.end(), [&](Clock::time_point at) { return at <= now; });
    if (due != sweeps_at_.end()) {
      sweeps_at_.erase(due, sweeps_at_.end());
      remove_dead_shared_memory();
    }
  }

  // A process that died without closing its participants (a signal, a crash) leaves Fast
  // DDS's shared memory in /dev/shm for good (dead_shared_memory.hpp).
  void remove_dead_shared_memory() {
    const rtgnav::RemovedSharedMemory removed = rtgnav::remove_dead_shared_memory();
    if (removed.files.empty()) return;
    char message[160];
    std::snprintf(message, sizeof message, "removed %zu shared-memory files (%.2f MB) that dead participants left in /dev/shm",
                  removed.files.size(), static_cast<double>(removed.bytes) / 1e6);
    log("INFO", "launch", message);
  }

  void reap() {
    for (auto& child : children_) {
      if (!child.running) continue;
      int status = 0;
      if (waitpid(child.pid, &status, WNOHANG) != child.pid) continue;
      drain(child);
      child.running = false;
      const auto& description = *child.description;
      const bool clean = WIFEXITED(status) && WEXITSTATUS(status) == 0;
      const std::string how = WIFEXITED(status) ? "exit code " + std::to_string(WEXITSTATUS(status))
                                                : std::string("signal ") + strsignal(WTERMSIG(status));
      if (clean) {
        log("INFO", description.label, "process has finished cleanly [pid " + std::to_string(child.pid) + "]");
      } else {
        log("ERROR", description.label, "process has died [pid " + std::to_string(child.pid) + ", " + how + "]");
        // Its segments once the others have let go of them: their watchdog unmaps a dead
        // participant's within about a second.
        sweeps_at_.push_back(Clock::now() + kSweepAfterDeath);
      }
      if (shutting_down_) continue;
      if (description.required) {
        log(clean ? "INFO" : "ERROR", "launch", "required process " + description.label + " ended: shutting down");
        if (!clean) exit_code_ = 1;
        shutting_down_ = true;
      } else if (description.respawn) {
        log("INFO", description.label, "respawning in " + std::to_string(description.respawn_delay_s) + " s");
        child.respawn_at = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                              std::chrono::duration<double>(description.respawn_delay_s));
      } else if (!clean) {
        exit_code_ = 1;
      }
    }
  }

  // Last started first: SIGINT, then SIGTERM, then SIGKILL, each after its timeout.
  void shut_down() {
    for (auto child = children_.rbegin(); child != children_.rend(); ++child) {
      child->respawn_at.reset();
      if (!child->running) continue;
      for (const auto& [signal, wait_s] : {std::pair<int, double>{SIGINT, options_.sigterm_after_s},
                                           {SIGTERM, options_.sigkill_after_s}, {SIGKILL, 5.0}}) {
        if (!child->running) break;
        if (signal != SIGINT) log("WARNING", child->description->label, std::string("still running: sending ") + strsignal(signal));
        kill(child->pid, signal);
        const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(wait_s));
        while (child->running && Clock::now() < deadline) step(std::chrono::milliseconds(20));
      }
    }
    while (any_running_or_respawning()) step(std::chrono::milliseconds(20));  // the last output
  }

  static constexpr std::chrono::seconds kSweepAfterDeath{3};

  SupervisorOptions options_;
  std::vector<Child> children_;
  std::vector<Clock::time_point> sweeps_at_;
  bool shutting_down_ = false;
  int exit_code_ = 0;
};

}  // namespace

int run_processes(const LaunchDescription& launch, const SupervisorOptions& options) {
  if (pipe2(g_signal_pipe, O_CLOEXEC | O_NONBLOCK) != 0) throw std::runtime_error("pipe for signals failed");
  struct sigaction action {};
  action.sa_handler = on_signal;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
  return Supervisor(launch, options).run();
}

}  // namespace rtgnav_tools
