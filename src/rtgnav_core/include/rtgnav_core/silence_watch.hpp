// When a topic that was heard goes quiet: the node's components fall back to what their
// configuration says once a source (power_budget's /power/status) has been silent for
// longer than a timeout. A topic never heard is not silent: there was nothing to miss yet.
#pragma once

#include <optional>

#include "rtgnav_core/time.hpp"

namespace rtgnav {

class SilenceWatch {
 public:
  explicit SilenceWatch(double timeout_s = 1.0) : timeout_s_(timeout_s) {}

  void heard(Time at) { last_heard_ = at; }
  // Seconds since it was last heard; 0 before it ever was.
  double silent_for_s(Time now) const { return last_heard_ ? (now - *last_heard_).seconds() : 0.0; }
  bool silent(Time now) const { return silent_for_s(now) > timeout_s_; }
  double timeout_s() const { return timeout_s_; }

 private:
  double timeout_s_;
  std::optional<Time> last_heard_;
};

}  // namespace rtgnav
