#include "rtgnav_core/intra_process.hpp"

#include <algorithm>

namespace rtgnav {

bool IntraProcessManager::matches(const PublisherEntry& p, const SubscriptionEntry& s) {
  // The same rules DDS applies: a subscription the DDS writer would not match does not
  // get intra-process copies either.
  return p.topic == s.topic && p.type == s.type && QoS::incompatibility(p.qos, s.qos).empty();
}

uint64_t IntraProcessManager::add_publisher(const std::string& topic, const std::string& type,
                                            const QoS& qos) {
  std::lock_guard<std::mutex> lock(mutex_);
  const uint64_t id = next_id_++;
  publishers_.emplace(id, PublisherEntry{topic, type, qos, {}});
  return id;
}

void IntraProcessManager::remove_publisher(uint64_t publisher_id) {
  std::lock_guard<std::mutex> lock(mutex_);
  publishers_.erase(publisher_id);
}

uint64_t IntraProcessManager::add_subscription(const std::string& topic, const std::string& type,
                                               const QoS& qos, Deliver deliver) {
  std::lock_guard<std::mutex> lock(mutex_);
  const uint64_t id = next_id_++;
  auto& entry = subscriptions_.emplace(id, SubscriptionEntry{topic, type, qos, std::move(deliver)}).first->second;
  if (qos.durability() == Durability::TransientLocal) {
    for (const auto& publisher : publishers_) {
      if (!matches(publisher.second, entry)) continue;
      for (const auto& message : publisher.second.kept) entry.deliver(message);
    }
  }
  return id;
}

void IntraProcessManager::remove_subscription(uint64_t subscription_id) {
  std::lock_guard<std::mutex> lock(mutex_);
  subscriptions_.erase(subscription_id);
}

void IntraProcessManager::publish(uint64_t publisher_id, const Message& message) {
  // Delivered under the lock, so a subscription removed by another thread is never called
  // after remove_subscription() returns; a delivery only queues and wakes an executor.
  std::lock_guard<std::mutex> lock(mutex_);
  auto found = publishers_.find(publisher_id);
  if (found == publishers_.end()) return;
  PublisherEntry& publisher = found->second;
  if (publisher.qos.durability() == Durability::TransientLocal) {
    publisher.kept.push_back(message);
    while (publisher.kept.size() > std::max<size_t>(publisher.qos.depth(), 1)) publisher.kept.pop_front();
  }
  for (const auto& subscription : subscriptions_) {
    if (matches(publisher, subscription.second)) subscription.second.deliver(message);
  }
}

size_t IntraProcessManager::matching_subscription_count(uint64_t publisher_id) const {
  std::lock_guard<std::mutex> lock(mutex_);
  auto found = publishers_.find(publisher_id);
  if (found == publishers_.end()) return 0;
  size_t count = 0;
  for (const auto& subscription : subscriptions_) count += matches(found->second, subscription.second);
  return count;
}

size_t IntraProcessManager::matching_publisher_count(const std::string& topic, const std::string& type,
                                                     const QoS& reader_qos) const {
  std::lock_guard<std::mutex> lock(mutex_);
  const SubscriptionEntry probe{topic, type, reader_qos, {}};
  size_t count = 0;
  for (const auto& publisher : publishers_) count += matches(publisher.second, probe);
  return count;
}

}  // namespace rtgnav
