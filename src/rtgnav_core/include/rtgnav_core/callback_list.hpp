// Callbacks that one party registers and another thread calls: a context's shutdown (the
// signal thread), a /clock update (a DDS thread), both waking executors. Once remove(id)
// returns, that callback is not running and will not run again, so whoever registered it
// may destroy what it captured. (Copying the list and calling outside its lock, as before,
// let an executor be destroyed under a call of its notify(): ThreadSanitizer saw the
// condition variable destroyed while the signal thread broadcast on it.)
#pragma once

#include <algorithm>
#include <functional>
#include <mutex>
#include <utility>
#include <vector>

namespace rtgnav {

class CallbackList {
 public:
  using Callback = std::function<void()>;

  size_t add(Callback callback) {
    std::lock_guard<std::mutex> lock(list_mutex_);
    callbacks_.emplace_back(next_id_, std::move(callback));
    return next_id_++;
  }

  // Waits for a call in flight on another thread (a callback may remove itself).
  void remove(size_t id) {
    std::lock_guard<std::recursive_mutex> calling(calling_mutex_);
    std::lock_guard<std::mutex> lock(list_mutex_);
    callbacks_.erase(std::remove_if(callbacks_.begin(), callbacks_.end(),
                                    [id](const auto& entry) { return entry.first == id; }),
                     callbacks_.end());
  }

  // Calls each callback once, in the order added, none that a callback before it removed.
  // The list's own lock is not held while calling: a callback may add or remove.
  void call_all() {
    std::lock_guard<std::recursive_mutex> calling(calling_mutex_);
    std::vector<size_t> ids;
    {
      std::lock_guard<std::mutex> lock(list_mutex_);
      for (const auto& entry : callbacks_) ids.push_back(entry.first);
    }
    for (const size_t id : ids) {
      Callback callback;
      {
        std::lock_guard<std::mutex> lock(list_mutex_);
        const auto it = std::find_if(callbacks_.begin(), callbacks_.end(),
                                     [id](const auto& entry) { return entry.first == id; });
        if (it == callbacks_.end()) continue;
        callback = it->second;
      }
      callback();
    }
  }

 private:
  std::recursive_mutex calling_mutex_;  // held while calling
  std::mutex list_mutex_;
  std::vector<std::pair<size_t, Callback>> callbacks_;
  size_t next_id_ = 0;
};

}  // namespace rtgnav
