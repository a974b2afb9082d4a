// Publisher<T>, as rclcpp::Publisher: publish(const T&), publish(std::unique_ptr<T>) and
// publish(std::shared_ptr<const T>). Inside the Context the same shared_ptr reaches every
// local subscription; remote readers get the serialized sample over DDS. With no remote
// reader matched and volatile durability nothing is serialized at all.
#pragma once

#include <atomic>
#include <memory>
#include <mutex>
#include <set>
#include <string>

#include "rtgnav_core/context.hpp"
#include "rtgnav_core/graph.hpp"
#include "rtgnav_core/qos.hpp"
#include "rtgnav_core/serialized_message.hpp"

namespace eprosima::fastdds::dds {
class DataWriter;
}

namespace rtgnav {

class PublisherBase {
 public:
  PublisherBase(std::shared_ptr<Context> context, const NodeName& node, const std::string& topic_name,
                const std::string& dds_type_name, eprosima::fastdds::dds::Topic* topic,
                const QoS& qos, bool use_intra_process);
  virtual ~PublisherBase();
  PublisherBase(const PublisherBase&) = delete;
  PublisherBase& operator=(const PublisherBase&) = delete;

  const std::string& get_topic_name() const { return topic_name_; }
  const std::string& get_type_name() const { return type_name_; }  // ROS name: "std_msgs/msg/String"
  const QoS& get_qos() const { return qos_; }
  uint64_t published_count() const { return published_.load(); }
  // Blocks until every matched reliable reader acknowledged what was written, or the
  // timeout passes (false); `topic pub --once` waits so its one sample is not lost.
  bool wait_for_acknowledgments(double timeout_s);
  const Gid& gid() const { return gid_; }
  // Subscriptions matched: other processes' (over DDS) plus this context's (intra-process).
  size_t get_subscription_count() const;
  size_t get_intra_process_subscription_count() const;
  size_t get_remote_subscription_count() const;

 protected:
  void publish_shared(const std::shared_ptr<const void>& message, const void* raw);
  void publish_serialized_only(const void* raw);
  // A local subscription needs the message now, or may join later (transient local).
  bool needs_intra_process_copy() const;

 private:
  bool dds_write_needed() const;
  void write_to_dds(const void* raw);
  struct WriterListener;

  std::shared_ptr<Context> context_;
  NodeName node_;
  std::string topic_name_;
  std::string type_name_;
  QoS qos_;
  bool use_intra_process_;
  uint64_t intra_process_id_ = 0;
  std::atomic<uint64_t> published_{0};
  std::atomic<uint64_t> failed_writes_{0};
  eprosima::fastdds::dds::DataWriter* writer_ = nullptr;
  std::unique_ptr<WriterListener> listener_;
  Gid gid_{};
};

template <typename T>
class Publisher : public PublisherBase {
 public:
  using PublisherBase::PublisherBase;

  void publish(const T& message) {
    if (needs_intra_process_copy()) {
      auto shared = std::make_shared<const T>(message);  // the one copy local readers share
      publish_shared(shared, shared.get());
    } else {
      publish_serialized_only(&message);
    }
  }
  void publish(std::unique_ptr<T> message) { publish(std::shared_ptr<const T>(std::move(message))); }
  void publish(const std::shared_ptr<const T>& message) { publish_shared(message, message.get()); }
};

// Publishes serialized bytes of a type known by name (Node::create_generic_publisher).
class GenericPublisher : public PublisherBase {
 public:
  using PublisherBase::PublisherBase;
  void publish(const SerializedMessage& message) { publish_serialized_only(&message); }
};

}  // namespace rtgnav
