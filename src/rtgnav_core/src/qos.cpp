#include "rtgnav_core/qos.hpp"

#include <stdexcept>

namespace rtgnav {

std::string QoS::to_string() const {
  std::string text;
  text += reliability_ == Reliability::Reliable ? "reliable"
          : reliability_ == Reliability::BestEffort ? "best_effort" : "system_default";
  text += ", ";
  text += durability_ == Durability::TransientLocal ? "transient_local"
          : durability_ == Durability::Volatile ? "volatile" : "system_default";
  text += ", ";
  text += history_ == History::KeepAll ? "keep_all"
          : history_ == History::KeepLast ? "keep_last(" + std::to_string(depth_) + ")"
                                          : "system_default";
  return text;
}

std::string QoS::incompatibility(const QoS& writer, const QoS& reader) {
  // Fast DDS defaults where SystemDefault: writers reliable, readers best effort; volatile.
  const bool writer_reliable = writer.reliability_ != Reliability::BestEffort;
  const bool reader_reliable = reader.reliability_ == Reliability::Reliable;
  if (reader_reliable && !writer_reliable) {
    return "the subscription requests reliable delivery, the publisher offers best effort";
  }
  const bool writer_transient = writer.durability_ == Durability::TransientLocal;
  const bool reader_transient = reader.durability_ == Durability::TransientLocal;
  if (reader_transient && !writer_transient) {
    return "the subscription requests transient_local durability, the publisher offers volatile";
  }
  return "";
}

QoS qos_profile_by_name(const std::string& name) {
  if (name == "default") return QoS(10);
  if (name == "sensor_data") return SensorDataQoS();
  if (name == "parameters") return ParametersQoS();
  if (name == "services_default") return ServicesQoS();
  if (name == "system_default") return SystemDefaultsQoS();
  if (name == "transient_local") return TransientLocalQoS();
  throw std::invalid_argument("unknown QoS profile '" + name +
                              "' (default, sensor_data, parameters, services_default, "
                              "system_default, transient_local)");
}

}  // namespace rtgnav
