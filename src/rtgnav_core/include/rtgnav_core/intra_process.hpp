// Intra-process delivery inside one Context: a publish hands the same
// shared_ptr<const T> to every local subscription of the topic — no serialization, no
// copy. Transient-local publishers keep their last `depth` messages for late joiners.
#pragma once

#include <cstdint>
#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "rtgnav_core/qos.hpp"

namespace rtgnav {

class IntraProcessManager {
 public:
  using Message = std::shared_ptr<const void>;
  using Deliver = std::function<void(const Message&)>;

  uint64_t add_publisher(const std::string& topic, const std::string& type, const QoS& qos);
  void remove_publisher(uint64_t publisher_id);
  // Registers a subscription; replays what matching transient-local publishers hold.
  uint64_t add_subscription(const std::string& topic, const std::string& type, const QoS& qos,
                            Deliver deliver);
  void remove_subscription(uint64_t subscription_id);

  // Hands the message to every matching local subscription.
  void publish(uint64_t publisher_id, const Message& message);

  size_t matching_subscription_count(uint64_t publisher_id) const;
  size_t matching_publisher_count(const std::string& topic, const std::string& type,
                                  const QoS& reader_qos) const;

 private:
  struct PublisherEntry {
    std::string topic, type;
    QoS qos;
    std::deque<Message> kept;  // transient local: the last qos.depth() messages
  };
  struct SubscriptionEntry {
    std::string topic, type;
    QoS qos;
    Deliver deliver;
  };
  static bool matches(const PublisherEntry& p, const SubscriptionEntry& s);

  mutable std::mutex mutex_;
  uint64_t next_id_ = 1;
  std::map<uint64_t, PublisherEntry> publishers_;
  std::map<uint64_t, SubscriptionEntry> subscriptions_;
};

}  // namespace rtgnav
