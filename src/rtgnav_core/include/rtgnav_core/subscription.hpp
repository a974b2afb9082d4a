// Subscription<T>, as rclcpp::Subscription: the callback takes std::shared_ptr<const T>
// (or const T&) and runs on the executor the node is added to. Messages from this
// Context's intra-process publishers arrive as the publisher's own shared_ptr; those from
// other processes are taken from the DDS reader. A local reader drops the DDS copy of a
// sample it already had intra-process, so nothing arrives twice.
#pragma once

#include <atomic>
#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <type_traits>

#include "rtgnav_core/context.hpp"
#include "rtgnav_core/executable.hpp"
#include "rtgnav_core/graph.hpp"
#include "rtgnav_core/qos.hpp"

namespace eprosima::fastdds::dds {
class DataReader;
}

namespace rtgnav {

class SubscriptionBase : public Executable {
 public:
  SubscriptionBase(std::shared_ptr<Context> context, const NodeName& node, const std::string& topic_name,
                   const std::string& dds_type_name, eprosima::fastdds::dds::Topic* topic,
                   const QoS& qos, bool use_intra_process, std::shared_ptr<Waker> waker);
  ~SubscriptionBase() override;

  bool is_ready() override;
  void execute() override;

  const std::string& get_topic_name() const { return topic_name_; }
  const std::string& get_type_name() const { return ros_type_name_; }  // "std_msgs/msg/String"
  const QoS& get_qos() const { return qos_; }
  const Gid& gid() const { return gid_; }
  size_t get_publisher_count() const;
  // Messages handed to the callback so far, and how they came.
  uint64_t intra_process_message_count() const { return intra_count_.load(); }
  uint64_t dds_message_count() const { return dds_count_.load(); }
  // Publishers on the topic whose QoS this subscription could not match (DDS reported).
  uint64_t incompatible_qos_count() const { return incompatible_qos_.load(); }
  // Messages published to this subscription that its callback never got: dropped from a
  // keep-last queue full of newer ones (the oldest go first), or lost on a best-effort link.
  // Counted from the gaps in each DDS writer's sequence numbers, after its first sample.
  uint64_t dropped_message_count() const { return intra_dropped_.load() + dds_dropped_.load(); }

 protected:
  // Must be called by the derived constructor (it needs the derived virtuals).
  void start();
  virtual std::shared_ptr<void> make_message() const = 0;
  virtual void dispatch(const std::shared_ptr<const void>& message) = 0;

 private:
  void deliver_intra_process(const std::shared_ptr<const void>& message);
  void count_dropped_before(const Gid& writer, int64_t sequence);
  struct ReaderListener;

  std::shared_ptr<Context> context_;
  NodeName node_;
  std::string topic_name_;
  std::string type_name_;      // DDS name
  std::string ros_type_name_;
  eprosima::fastdds::dds::Topic* topic_;
  QoS qos_;
  bool use_intra_process_;
  std::shared_ptr<Waker> waker_;
  uint64_t intra_process_id_ = 0;
  eprosima::fastdds::dds::DataReader* reader_ = nullptr;
  std::unique_ptr<ReaderListener> listener_;
  Gid gid_{};
  std::mutex queue_mutex_;
  std::deque<std::shared_ptr<const void>> intra_queue_;
  std::atomic<bool> dds_data_{false};
  std::atomic<uint64_t> intra_count_{0}, dds_count_{0}, incompatible_qos_{0};
  std::atomic<uint64_t> intra_dropped_{0}, dds_dropped_{0};
  std::map<Gid, int64_t> last_sequence_;  // per DDS writer; taken on the executor only
};

template <typename T>
class Subscription : public SubscriptionBase {
 public:
  using Callback = std::function<void(std::shared_ptr<const T>)>;

  template <typename... BaseArgs>
  Subscription(Callback callback, BaseArgs&&... args)
      : SubscriptionBase(std::forward<BaseArgs>(args)...), callback_(std::move(callback)) {
    start();
  }

 protected:
  std::shared_ptr<void> make_message() const override { return std::make_shared<T>(); }
  void dispatch(const std::shared_ptr<const void>& message) override {
    callback_(std::static_pointer_cast<const T>(message));
  }

 private:
  Callback callback_;
};

}  // namespace rtgnav
