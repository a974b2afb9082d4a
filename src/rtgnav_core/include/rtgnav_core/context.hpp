// A Context is one DomainParticipant shared by all nodes of a process (or of a test),
// with what they share: Fast DDS publisher/subscriber, registered types and topics,
// intra-process delivery, simulated time, logging settings and the ROS graph.
//
// The participant follows ROS 2's environment:
//   ROS_DOMAIN_ID                      domain (default 0)
//   ROS_LOCALHOST_ONLY=1 or ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST
//                                      UDPv4 on 127.0.0.1 plus shared memory only
//   FASTRTPS_DEFAULT_PROFILES_FILE     Fast DDS XML profiles (its default participant profile)
//   RTGNAV_GID_SIZE=24                 ros_discovery_info for ROS 2 Humble peers (default 16)
//   ROS_SECURITY_*                     DDS Security from an SROS2 keystore (security.hpp)
// and announces USER_DATA "enclave=<enclave>;" as rmw_fastrtps does.
#pragma once

#include <array>
#include <atomic>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "rtgnav_core/callback_list.hpp"
#include "rtgnav_core/intra_process.hpp"
#include "rtgnav_core/logger.hpp"
#include "rtgnav_core/refusing_malformed.hpp"
#include "rtgnav_core/ros_args.hpp"
#include "rtgnav_core/time_source.hpp"
#include "rtgnav_core/type_support.hpp"

namespace eprosima::fastdds::dds {
class DomainParticipant;
class DomainParticipantListener;
class Publisher;
class Subscriber;
class Topic;
class TopicDataType;
}  // namespace eprosima::fastdds::dds

namespace rtgnav {

class GraphCache;

// Discovery range, as ROS 2 names it.
enum class DiscoveryRange { Localhost, Subnet };

struct ContextOptions {
  std::optional<int> domain_id;                 // unset: ROS_DOMAIN_ID, else 0
  std::optional<DiscoveryRange> discovery_range;  // unset: from the environment
  std::string profiles_file;     // Fast DDS XML profiles to load (besides the env var's)
  std::string participant_profile;  // a participant profile name in those files
  bool enable_dds = true;        // false: intra-process only, no participant at all
  std::vector<std::string> arguments;  // process-wide --ros-args, e.g. argv of main()
  size_t gid_size = 0;           // ros_discovery_info gid bytes: 16 (Iron and later), 24 (Humble);
                                 // 0: RTGNAV_GID_SIZE, else 16
  bool install_signal_handlers = false;  // SIGINT/SIGTERM shut the context down (executables)
};

// Thrown when the participant cannot be created or configured; names the setting at fault.
struct ContextError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class Context : public std::enable_shared_from_this<Context> {
 public:
  static std::shared_ptr<Context> make(ContextOptions options = {});
  ~Context();
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;

  bool dds_enabled() const { return participant_ != nullptr; }
  eprosima::fastdds::dds::DomainParticipant* participant() const { return participant_; }
  eprosima::fastdds::dds::Publisher* dds_publisher() const { return dds_publisher_; }
  eprosima::fastdds::dds::Subscriber* dds_subscriber() const { return dds_subscriber_; }
  int domain_id() const { return domain_id_; }
  size_t gid_size() const { return gid_size_; }
  DiscoveryRange discovery_range() const { return discovery_range_; }
  // False when RTGNAV_SHARED_MEMORY=0: the participant has no shared-memory transport.
  bool shared_memory() const { return shared_memory_; }
  const ContextOptions& options() const { return options_; }
  const RosArgs& global_arguments() const { return global_arguments_; }
  // The enclave: ROS_SECURITY_ENCLAVE_OVERRIDE, --enclave, else "/".
  const std::string& enclave() const { return enclave_; }
  // For an entity Fast DDS refused: "" unsecured, else which enclave's permissions to read.
  std::string permission_hint(const std::string& action) const;

  // The DDS topic for a ROS topic of message type T (registering T on first use).
  template <typename T>
  eprosima::fastdds::dds::Topic* topic_for(const std::string& fully_qualified_topic) {
    using Support = MessageTypeSupport<T>;
    return topic_for(fully_qualified_topic, Support::dds_type_name(),
                     [] { return new RefusingMalformed<typename Support::PubSubType>(); });
  }
  eprosima::fastdds::dds::Topic* topic_for(
      const std::string& fully_qualified_topic, const std::string& dds_type_name,
      const std::function<eprosima::fastdds::dds::TopicDataType*()>& make_type);

  IntraProcessManager& intra_process() { return intra_process_; }
  // Writers that deliver intra-process: their DDS samples are dropped by local readers
  // that took the intra-process copy (nothing arrives twice).
  void add_intra_process_writer(const std::array<uint8_t, 16>& guid);
  void remove_intra_process_writer(const std::array<uint8_t, 16>& guid);
  bool is_intra_process_writer(const std::array<uint8_t, 16>& guid) const;

  const std::shared_ptr<TimeSource>& time_source();  // subscribes to /clock on first call
  const std::shared_ptr<LoggingConfig>& logging() const { return logging_; }
  GraphCache& graph() { return *graph_; }

  // Ends the context: executors return, ok() turns false. Safe from any thread.
  void shutdown(const std::string& reason = "shutdown requested");
  bool ok() const { return !shut_down_.load(); }
  const std::string& shutdown_reason() const { return shutdown_reason_; }
  size_t add_shutdown_callback(std::function<void()> callback);
  // Once it returns, that callback is not running (on the thread that shuts down) and will not run.
  void remove_shutdown_callback(size_t id);

  // Counts every sample serialized to DDS by this context's publishers (tests assert the
  // intra-process path keeps it at zero).
  std::atomic<uint64_t> dds_samples_written{0};

 private:
  explicit Context(ContextOptions options);
  void create_participant();
  void destroy_participant();  // the DDS entities and the participant, listener first
  void subscribe_clock();

  ContextOptions options_;
  RosArgs global_arguments_;
  int domain_id_ = 0;
  size_t gid_size_ = 16;
  DiscoveryRange discovery_range_ = DiscoveryRange::Subnet;
  bool shared_memory_ = true;
  std::string enclave_ = "/";
  bool secured_ = false;
  std::unique_ptr<eprosima::fastdds::dds::DomainParticipantListener> participant_listener_;
  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
  eprosima::fastdds::dds::Publisher* dds_publisher_ = nullptr;
  eprosima::fastdds::dds::Subscriber* dds_subscriber_ = nullptr;
  std::mutex topics_mutex_;
  std::map<std::string, eprosima::fastdds::dds::Topic*> topics_;
  IntraProcessManager intra_process_;
  mutable std::mutex intra_writers_mutex_;
  std::vector<std::array<uint8_t, 16>> intra_writers_;
  std::shared_ptr<LoggingConfig> logging_;
  std::mutex time_source_mutex_;
  std::shared_ptr<TimeSource> time_source_;
  struct ClockReader;
  std::unique_ptr<ClockReader> clock_reader_;
  std::unique_ptr<GraphCache> graph_;
  std::atomic<bool> shut_down_{false};
  std::string shutdown_reason_;
  std::mutex shutdown_mutex_;  // the reason, written once
  CallbackList shutdown_callbacks_;
};

// ROS_DOMAIN_ID (0..232), 0 when unset; a ContextError naming the value otherwise.
int domain_id_from_environment();

// The process's default context, created on first use with default options.
std::shared_ptr<Context> default_context();

}  // namespace rtgnav
