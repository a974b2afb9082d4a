// Quality of service, with the profiles ROS 2 names (rmw/qos_profiles.h):
//   QoS(10)                  default: reliable, volatile, keep last 10
//   SensorDataQoS()          best effort, volatile, keep last 5
//   ParametersQoS()          reliable, volatile, keep last 1000
//   ServicesQoS()            reliable, volatile, keep last 10
//   SystemDefaultsQoS()      the DDS implementation's defaults
//   TransientLocalQoS(1)     reliable, transient local: maps, plans, goals (late joiners get the last)
#pragma once

#include <cstddef>
#include <string>


namespace rtgnav {

enum class Reliability { Reliable, BestEffort, SystemDefault };
enum class Durability { Volatile, TransientLocal, SystemDefault };
enum class History { KeepLast, KeepAll, SystemDefault };

class QoS {
 public:
  explicit QoS(size_t depth = 10) : depth_(depth) {}

  QoS& keep_last(size_t depth) { history_ = History::KeepLast; depth_ = depth; return *this; }
  QoS& keep_all() { history_ = History::KeepAll; return *this; }
  QoS& reliable() { reliability_ = Reliability::Reliable; return *this; }
  QoS& best_effort() { reliability_ = Reliability::BestEffort; return *this; }
  QoS& durability_volatile() { durability_ = Durability::Volatile; return *this; }
  QoS& transient_local() { durability_ = Durability::TransientLocal; return *this; }
  QoS& reliability(Reliability r) { reliability_ = r; return *this; }
  QoS& durability(Durability d) { durability_ = d; return *this; }
  QoS& history(History h) { history_ = h; return *this; }

  Reliability reliability() const { return reliability_; }
  Durability durability() const { return durability_; }
  History history() const { return history_; }
  size_t depth() const { return depth_; }

  // "reliable, volatile, keep_last(10)"
  std::string to_string() const;

  // Would a reader with `reader` QoS match a writer with `writer` QoS (DDS request/offered
  // rules for reliability and durability)? Empty when compatible, else the reason.
  static std::string incompatibility(const QoS& writer, const QoS& reader);

 private:
  Reliability reliability_ = Reliability::Reliable;
  Durability durability_ = Durability::Volatile;
  History history_ = History::KeepLast;
  size_t depth_;
};

struct SensorDataQoS : QoS {
  SensorDataQoS() : QoS(5) { best_effort(); }
};
struct ParametersQoS : QoS {
  ParametersQoS() : QoS(1000) {}
};
struct ServicesQoS : QoS {
  ServicesQoS() : QoS(10) {}
};
struct SystemDefaultsQoS : QoS {
  SystemDefaultsQoS() : QoS(1) {
    reliability(Reliability::SystemDefault).durability(Durability::SystemDefault)
        .history(History::SystemDefault);
  }
};
struct TransientLocalQoS : QoS {
  explicit TransientLocalQoS(size_t depth = 1) : QoS(depth) { transient_local(); }
};

// A profile by its ROS 2 name: "default", "sensor_data", "parameters", "services_default",
// "system_default", "transient_local"; throws std::invalid_argument naming the profile.
QoS qos_profile_by_name(const std::string& name);

}  // namespace rtgnav
