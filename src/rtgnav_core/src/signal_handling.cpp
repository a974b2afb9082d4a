#include "signal_handling.hpp"

#include <semaphore.h>

#include <algorithm>
#include <atomic>
#include <csignal>
#include <mutex>
#include <thread>
#include <vector>

#include "rtgnav_core/context.hpp"

namespace rtgnav {
namespace {

// A signal handler may do almost nothing: it posts a semaphore, and a watcher thread
// does the shutting down. This is process-wide state by nature (signals are).
struct SignalState {
  sem_t semaphore;
  std::atomic<int> last_signal{0};
  std::mutex mutex;
  // Raw pointers, removed by ~Context under `mutex`: the watcher never owns a Context,
  // so a Context is never destroyed on the watcher thread (after main returned).
  std::vector<Context*> contexts;
  bool watcher_started = false;
  SignalState() { sem_init(&semaphore, 0, 0); }
};

SignalState& state() {
  static SignalState* instance = new SignalState();  // never destroyed: the watcher outlives main
  return *instance;
}

extern "C" void on_shutdown_signal(int signal_number) {
  state().last_signal.store(signal_number);
  sem_post(&state().semaphore);
}

void watch_signals() {
  while (true) {
    while (sem_wait(&state().semaphore) != 0) {}
    const int signal_number = state().last_signal.load();
    std::lock_guard<std::mutex> lock(state().mutex);
    for (Context* context : state().contexts) {
      context->shutdown(signal_number == SIGINT ? "SIGINT" : "SIGTERM");
    }
  }
}

}  // namespace

void install_shutdown_signal_handlers(const std::shared_ptr<Context>& context) {
  std::lock_guard<std::mutex> lock(state().mutex);
  state().contexts.push_back(context.get());
  if (!state().watcher_started) {
    state().watcher_started = true;
    std::thread(watch_signals).detach();
    struct sigaction action {};
    action.sa_handler = on_shutdown_signal;
    sigemptyset(&action.sa_mask);
    sigaction(SIGINT, &action, nullptr);
    sigaction(SIGTERM, &action, nullptr);
  }
}

void uninstall_shutdown_signal_handlers(const Context* context) {
  std::lock_guard<std::mutex> lock(state().mutex);
  auto& contexts = state().contexts;
  contexts.erase(std::remove(contexts.begin(), contexts.end(), context), contexts.end());
}

}  // namespace rtgnav
