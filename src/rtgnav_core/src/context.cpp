#include "rtgnav_core/context.hpp"

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastdds/rtps/transport/shared_mem/SharedMemTransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <map>
#include <mutex>
#include <set>
#include <typeinfo>

#include "dds_guid.hpp"
#include "fresh_participant_id.hpp"
#include "rosgraph_msgs/msg/clock.hpp"
#include "rtgnav_core/graph.hpp"
#include "rtgnav_core/qos.hpp"
#include "rtgnav_core/security.hpp"
#include "signal_handling.hpp"

namespace fdds = eprosima::fastdds::dds;

namespace rtgnav {
namespace {

std::string env(const char* name) {
  const char* value = std::getenv(name);
  return value ? value : "";
}

// Most participants of one domain on one host that discover each other without multicast.
constexpr uint32_t kLoopbackParticipantsMax = 32;

// The participant ids this process's contexts chose (fresh_participant_id.hpp): Fast DDS
// refuses a second participant of the process with one of them, whatever its domain.
std::mutex process_participant_ids_mutex;
std::map<const void*, uint32_t> process_participant_ids;  // by the context that chose it

std::set<uint32_t> ids_taken_in_process() {
  std::set<uint32_t> ids;
  for (const auto& [context, id] : process_participant_ids) ids.insert(id);
  return ids;
}

// A secured participant's discovery and handshake traffic, received on one socket: one
// receiving thread. Fast DDS 2.9's SecurityManager matches each newly discovered
// participant through shared scratch proxies (match_builtin_endpoints,
// match_builtin_key_exchange_endpoints) without a lock, so two participants met at once
// on two threads (multicast, UDP and shared-memory unicast each have one) could cross
// their locators: that pair never matched (fixed upstream after 2.9, eProsima/Fast-DDS
// PR 3362). Unicast only, so the peers of this host are its initial peers; user data
// still goes over shared memory.
void receive_discovery_on_one_socket(fdds::DomainParticipantQos& qos,
                                     eprosima::fastdds::rtps::UDPv4TransportDescriptor& udp) {
  eprosima::fastrtps::rtps::Locator_t loopback;  // port 0: Fast DDS's ports for the domain
  loopback.kind = LOCATOR_KIND_UDPv4;
  eprosima::fastrtps::rtps::IPLocator::setIPv4(loopback, 127, 0, 0, 1);
  qos.wire_protocol().builtin.metatrafficUnicastLocatorList.clear();
  qos.wire_protocol().builtin.metatrafficMulticastLocatorList.clear();
  qos.wire_protocol().builtin.metatrafficUnicastLocatorList.push_back(loopback);
  qos.wire_protocol().builtin.initialPeersList.push_back(loopback);
  udp.maxInitialPeersRange = kLoopbackParticipantsMax;
}

// Fast DDS 2.9 sends a new participant's first announcement before it attaches its
// receivers (RTPSParticipantImpl::enable: BuiltinProtocols::enable, then RegisterReceiver).
// An answer that comes back in that gap is dropped — a peer on the same core answers
// within 0.2 ms — and the peer, which knows the newcomer by then, answers it again only
// at its next periodic announcement. At Fast DDS's default period, 3 s, `rtgnav topic
// list` then saw nothing in its 1 s window (7 of 16 runs with both on one core). The same
// order is in Fast DDS's master, so rtgnav's participants announce every 0.5 s unless a
// profile sets the period; the lease (20 s) is unchanged.
void announce_often_for_late_joiners(fdds::DomainParticipantQos& qos) {
  auto& period = qos.wire_protocol().builtin.discovery_config.leaseDuration_announcementperiod;
  if (period == eprosima::fastrtps::Duration_t(3, 0)) period = eprosima::fastrtps::Duration_t(0, 500000000);
}

size_t gid_size_from_environment() {
  const std::string text = env("RTGNAV_GID_SIZE");
  if (text.empty()) return 16;
  if (text == "16" || text == "24") return std::stoul(text);
  throw ContextError("RTGNAV_GID_SIZE='" + text + "' is not 16 (ROS 2 Iron and later) or 24 (Humble)");
}

DiscoveryRange discovery_range_from_environment() {
  const std::string range = env("ROS_AUTOMATIC_DISCOVERY_RANGE");
  if (range == "LOCALHOST" || range == "OFF") return DiscoveryRange::Localhost;
  if (!range.empty() && range != "SUBNET" && range != "SYSTEM_DEFAULT") {
    throw ContextError("ROS_AUTOMATIC_DISCOVERY_RANGE='" + range +
                       "' is not one of LOCALHOST, SUBNET, SYSTEM_DEFAULT, OFF");
  }
  const std::string localhost_only = env("ROS_LOCALHOST_ONLY");
  if (localhost_only == "1") return DiscoveryRange::Localhost;
  if (!localhost_only.empty() && localhost_only != "0") {
    throw ContextError("ROS_LOCALHOST_ONLY='" + localhost_only + "' is not 0 or 1");
  }
  return DiscoveryRange::Subnet;
}

// RTGNAV_SHARED_MEMORY=0: the participant talks over UDP only. A process killed while it
// holds a shared-memory port's mutex (Fast DDS 2.9's are not robust) leaves every sender
// into that port waiting 1 s a send (seen: the simulator's publishing thread stalled in
// SharedMemTransport::push_discard after perception was killed); over UDP nothing of a
// dead process stays locked.
bool shared_memory_from_environment() {
  const std::string value = env("RTGNAV_SHARED_MEMORY");
  if (value.empty() || value == "1") return true;
  if (value == "0") return false;
  throw ContextError("RTGNAV_SHARED_MEMORY='" + value + "' is not 0 or 1");
}

// Forwards Fast DDS discovery of other participants' endpoints to the graph.
class ParticipantListener : public fdds::DomainParticipantListener {
 public:
  explicit ParticipantListener(GraphCache& graph) : graph_(graph) {}

  void on_participant_discovery(fdds::DomainParticipant*,
                                eprosima::fastrtps::rtps::ParticipantDiscoveryInfo&& info) override {
    using Info = eprosima::fastrtps::rtps::ParticipantDiscoveryInfo;
    if (info.status == Info::REMOVED_PARTICIPANT || info.status == Info::DROPPED_PARTICIPANT) {
      graph_.on_remote_participant_gone(guid_prefix_of(to_gid(info.info.m_guid)));
    }
  }
  void on_subscriber_discovery(fdds::DomainParticipant*,
                               eprosima::fastrtps::rtps::ReaderDiscoveryInfo&& info) override {
    using Info = eprosima::fastrtps::rtps::ReaderDiscoveryInfo;
    forward(info.info, /*is_publisher=*/false, info.status != Info::REMOVED_READER);
  }
  void on_publisher_discovery(fdds::DomainParticipant*,
                              eprosima::fastrtps::rtps::WriterDiscoveryInfo&& info) override {
    using Info = eprosima::fastrtps::rtps::WriterDiscoveryInfo;
    forward(info.info, /*is_publisher=*/true, info.status != Info::REMOVED_WRITER);
  }

 private:
  // ReaderProxyData and WriterProxyData share these accessors.
  template <typename ProxyData>
  void forward(const ProxyData& data, bool is_publisher, bool present) {
    EndpointInfo endpoint;
    endpoint.gid = to_gid(data.guid());
    endpoint.is_publisher = is_publisher;
    endpoint.topic_name = data.topicName().to_string();
    endpoint.type_name = data.typeName().to_string();
    endpoint.reliability = data.m_qos.m_reliability.kind == fdds::RELIABLE_RELIABILITY_QOS ? "reliable" : "best_effort";
    endpoint.durability = data.m_qos.m_durability.kind == fdds::VOLATILE_DURABILITY_QOS ? "volatile" : "transient_local";
    graph_.on_remote_endpoint(endpoint, present);
  }

  GraphCache& graph_;
};

}  // namespace

int domain_id_from_environment() {
  const std::string text = env("ROS_DOMAIN_ID");
  if (text.empty()) return 0;
  char* end = nullptr;
  const long id = std::strtol(text.c_str(), &end, 10);
  // 232 is the largest domain id the RTPS port mapping allows (ROS 2 docs).
  if (*end != '\0' || id < 0 || id > 232) {
    throw ContextError("ROS_DOMAIN_ID='" + text + "' is not a domain id (an integer 0..232)");
  }
  return static_cast<int>(id);
}

// Reads /clock into the Context's TimeSource on the DDS thread: simulated time must
// advance even while every executor thread is busy or waiting on it.
struct Context::ClockReader : fdds::DataReaderListener {
  explicit ClockReader(std::shared_ptr<TimeSource> source) : time_source(std::move(source)) {}
  void on_data_available(fdds::DataReader* reader) override {
    rosgraph_msgs::msg::Clock clock;
    fdds::SampleInfo info;
    while (reader->take_next_sample(&clock, &info) == eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
      if (info.valid_data && !time_source->driven_by_executor()) time_source->set(Time(clock.clock()));
    }
  }
  std::shared_ptr<TimeSource> time_source;
  fdds::DataReader* reader = nullptr;
};

std::shared_ptr<Context> Context::make(ContextOptions options) {
  std::shared_ptr<Context> context(new Context(std::move(options)));
  if (context->options_.install_signal_handlers) install_shutdown_signal_handlers(context);
  return context;
}

Context::Context(ContextOptions options)
    : options_(std::move(options)), logging_(std::make_shared<LoggingConfig>()) {
  std::vector<std::string> argv = {"rtgnav"};
  argv.insert(argv.end(), options_.arguments.begin(), options_.arguments.end());
  try {
    global_arguments_ = parse_ros_args(argv);
    for (const auto& level : global_arguments_.log_levels) {
      if (level.logger_name.empty()) {
        logging_->set_default_level(parse_log_level(level.level));
      } else {
        logging_->set_level(level.logger_name, parse_log_level(level.level));
      }
    }
  } catch (const std::exception& error) {
    throw ContextError(std::string("bad --ros-args: ") + error.what());
  }
  gid_size_ = options_.gid_size != 0 ? options_.gid_size : gid_size_from_environment();
  if (gid_size_ != 16 && gid_size_ != 24) {
    throw ContextError("gid size " + std::to_string(gid_size_) +
                       " is not one of 16 (ROS 2 Iron and later) or 24 (Humble)");
  }
  domain_id_ = options_.domain_id ? *options_.domain_id : domain_id_from_environment();
  if (domain_id_ < 0 || domain_id_ > 232) {
    throw ContextError("domain id " + std::to_string(domain_id_) + " is outside 0..232");
  }
  discovery_range_ = options_.discovery_range ? *options_.discovery_range
                                              : discovery_range_from_environment();
  graph_ = std::make_unique<GraphCache>(*this);
  if (options_.enable_dds) {
    try {
      create_participant();
    } catch (...) {
      // No destructor runs for a constructor that throws: a participant left behind went on
      // calling its listener into the freed graph_ (a segfault at exit).
      destroy_participant();
      throw;
    }
  }
}

void Context::create_participant() {
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  if (!options_.profiles_file.empty() &&
      factory->load_XML_profiles_file(options_.profiles_file) != eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
    throw ContextError("cannot load Fast DDS profiles file '" + options_.profiles_file + "'");
  }
  // Start from Fast DDS's default participant QoS, with the default profile of
  // FASTRTPS_DEFAULT_PROFILES_FILE if the environment names one. Fast DDS reads that file
  // only in load_profiles() (which create_participant calls too late for us): without it the
  // default QoS is the built-in one and the file is silently ignored.
  if (factory->load_profiles() != eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
    throw ContextError("Fast DDS cannot load the profiles of FASTRTPS_DEFAULT_PROFILES_FILE='" +
                       env("FASTRTPS_DEFAULT_PROFILES_FILE") + "' (see its log above)");
  }
  fdds::DomainParticipantQos qos = factory->get_default_participant_qos();
  if (!options_.participant_profile.empty() &&
      factory->get_participant_qos_from_profile(options_.participant_profile, qos) !=
          eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
    throw ContextError("no participant profile '" + options_.participant_profile +
                       "' in the loaded Fast DDS profiles");
  }
  qos.name("rtgnav");
  announce_often_for_late_joiners(qos);
  ParticipantSecurity security;
  SecuritySettings security_settings;
  try {
    security_settings = security_settings_from_environment(global_arguments_.enclave);
    security = participant_security(security_settings);
  } catch (const SecurityError& error) {
    throw ContextError(error.what());
  }
  if (!security.warning.empty()) {
    Logger("rtgnav.security", logging_).log(LogLevel::Warn, "%s", security.warning.c_str());
  }
  for (const auto& [name, value] : security.properties) qos.properties().properties().emplace_back(name, value);
  enclave_ = security_settings.enclave;
  const std::string user_data = "enclave=" + enclave_ + ";";  // as rmw_fastrtps announces it
  qos.user_data().data_vec(std::vector<eprosima::fastrtps::rtps::octet>(user_data.begin(), user_data.end()));
  shared_memory_ = shared_memory_from_environment();
  if (discovery_range_ == DiscoveryRange::Localhost || !shared_memory_) {
    // What ROS_LOCALHOST_ONLY=1 makes rmw_fastrtps do: UDP on loopback only, plus shared
    // memory; Fast DDS's built-in transports are the same without the loopback limit.
    auto udp = std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>();
    if (discovery_range_ == DiscoveryRange::Localhost) udp->interfaceWhiteList.emplace_back("127.0.0.1");
    qos.transport().use_builtin_transports = false;
    qos.transport().user_transports = {udp};
    if (shared_memory_) {
      qos.transport().user_transports.insert(qos.transport().user_transports.begin(),
                                             std::make_shared<eprosima::fastdds::rtps::SharedMemTransportDescriptor>());
    }
    if (discovery_range_ == DiscoveryRange::Localhost && !security.properties.empty()) {
      receive_discovery_on_one_socket(qos, *udp);
    }
  }
  std::unique_lock<std::mutex> ids_lock(process_participant_ids_mutex);
  std::optional<ParticipantIdLock> machine_ids_lock;  // held until the participant's ports are bound
  if (qos.wire_protocol().participant_id < 0) {  // not set by a profile: not the id of a process that died
    machine_ids_lock.emplace();
    const auto& port = qos.wire_protocol().port;
    const ParticipantPorts ports{port.portBase, port.domainIDGain, port.participantIDGain, port.offsetd1, port.offsetd3};
    // A secured participant is found at its initial peers only: the ids they cover.
    const uint32_t limit = security.properties.empty() ? 120 : kLoopbackParticipantsMax;
    if (const auto id = fresh_participant_id(ports, static_cast<uint32_t>(domain_id_), limit, ids_taken_in_process())) {
      qos.wire_protocol().participant_id = static_cast<int32_t>(*id);
    }
  }
  participant_listener_ = std::make_unique<ParticipantListener>(*graph_);
  participant_ = factory->create_participant(static_cast<fdds::DomainId_t>(domain_id_), qos,
                                             participant_listener_.get(), fdds::StatusMask::none());
  if (participant_ != nullptr && qos.wire_protocol().participant_id >= 0) {
    process_participant_ids[this] = static_cast<uint32_t>(qos.wire_protocol().participant_id);
  }
  machine_ids_lock.reset();
  ids_lock.unlock();
  if (participant_ == nullptr && !security.properties.empty()) {
    throw ContextError("Fast DDS could not create a secured participant for enclave '" + enclave_ + "' from " +
                       security_settings.enclave_directory + " (see its log above): the permissions must grant " +
                       "the certificate's subject, within their validity, on domain " + std::to_string(domain_id_));
  }
  if (participant_ == nullptr) {
    throw ContextError("Fast DDS could not create a participant on domain " +
                       std::to_string(domain_id_) + " (see its log above)");
  }
  secured_ = !security.properties.empty();
  dds_publisher_ = participant_->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
  dds_subscriber_ = participant_->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
  if (dds_publisher_ == nullptr || dds_subscriber_ == nullptr) {
    throw ContextError("Fast DDS could not create the publisher/subscriber of the participant");
  }
  graph_->start();
}

Context::~Context() {
  uninstall_shutdown_signal_handlers(this);
  shutdown("context destroyed");
  destroy_participant();
}

void Context::destroy_participant() {
  if (participant_ != nullptr) {
    // The listener first: Fast DDS's threads call it (a remote participant gone) until it is
    // detached, and it writes to graph_. Destroyed under a running callback, graph_'s mutex
    // held that thread, which held the discovery lock delete_participant waits for: a
    // secured listener hung on Ctrl-C for good. set_listener waits for a running callback.
    participant_->set_listener(nullptr);
    if (clock_reader_ && clock_reader_->reader) dds_subscriber_->delete_datareader(clock_reader_->reader);
    graph_.reset();  // deletes its DDS entities
    participant_->delete_contained_entities();
    fdds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
    participant_ = nullptr;
    std::lock_guard<std::mutex> lock(process_participant_ids_mutex);
    process_participant_ids.erase(this);
  }
}

fdds::Topic* Context::topic_for(const std::string& fully_qualified_topic,
                               const std::string& dds_type_name,
                               const std::function<fdds::TopicDataType*()>& make_type) {
  if (participant_ == nullptr) return nullptr;
  const std::string dds_name = fully_qualified_topic.rfind("rt/", 0) == 0 ||
                                       fully_qualified_topic.front() != '/'
                                   ? fully_qualified_topic
                                   : "rt" + fully_qualified_topic;
  std::lock_guard<std::mutex> lock(topics_mutex_);
  fdds::TypeSupport type(make_type());
  const fdds::TypeSupport registered = participant_->find_type(dds_type_name);
  if (registered.empty()) {
    if (type.register_type(participant_) != eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
      throw ContextError("cannot register type '" + dds_type_name + "'");
    }
  } else if (typeid(*registered.get()) != typeid(*type.get())) {
    // One participant holds one type support per name: a generated and a generic
    // (serialized) one would each read the other's samples as their own.
    throw std::invalid_argument("type '" + ros_type_from_dds(dds_type_name) +
                                "' is used both generated and generic (serialized) in this process");
  }
  auto found = topics_.find(dds_name);
  if (found != topics_.end()) {
    if (found->second->get_type_name() != dds_type_name) {
      throw std::invalid_argument("topic '" + fully_qualified_topic + "' is already used with type '" +
                                  ros_type_from_dds(found->second->get_type_name()) +
                                  "' in this process, not '" + ros_type_from_dds(dds_type_name) + "'");
    }
    return found->second;
  }
  fdds::Topic* topic = participant_->create_topic(dds_name, dds_type_name, fdds::TOPIC_QOS_DEFAULT);
  if (topic == nullptr) throw ContextError("cannot create DDS topic '" + dds_name + "'");
  topics_.emplace(dds_name, topic);
  return topic;
}

std::string Context::permission_hint(const std::string& action) const {
  if (!secured_) return "";
  return " (DDS Security: do the permissions of enclave '" + enclave_ + "' allow it to " + action + " this topic?)";
}

void Context::add_intra_process_writer(const std::array<uint8_t, 16>& guid) {
  std::lock_guard<std::mutex> lock(intra_writers_mutex_);
  intra_writers_.push_back(guid);
}

void Context::remove_intra_process_writer(const std::array<uint8_t, 16>& guid) {
  std::lock_guard<std::mutex> lock(intra_writers_mutex_);
  intra_writers_.erase(std::remove(intra_writers_.begin(), intra_writers_.end(), guid),
                       intra_writers_.end());
}

bool Context::is_intra_process_writer(const std::array<uint8_t, 16>& guid) const {
  std::lock_guard<std::mutex> lock(intra_writers_mutex_);
  return std::find(intra_writers_.begin(), intra_writers_.end(), guid) != intra_writers_.end();
}

const std::shared_ptr<TimeSource>& Context::time_source() {
  std::lock_guard<std::mutex> lock(time_source_mutex_);
  if (!time_source_) {
    time_source_ = std::make_shared<TimeSource>();
    if (participant_ != nullptr) subscribe_clock();
  }
  return time_source_;
}

void Context::subscribe_clock() {
  fdds::Topic* topic = topic_for<rosgraph_msgs::msg::Clock>("/clock");
  clock_reader_ = std::make_unique<ClockReader>(time_source_);
  // rclcpp's ClockQoS: best effort, keep last 1 — matches reliable and best-effort publishers.
  fdds::DataReaderQos reader_qos = fdds::DATAREADER_QOS_DEFAULT;
  reader_qos.reliability().kind = fdds::BEST_EFFORT_RELIABILITY_QOS;
  reader_qos.history().kind = fdds::KEEP_LAST_HISTORY_QOS;
  reader_qos.history().depth = 1;
  clock_reader_->reader = dds_subscriber_->create_datareader(topic, reader_qos, clock_reader_.get());
  if (clock_reader_->reader == nullptr) throw ContextError("cannot subscribe to /clock");
}

void Context::shutdown(const std::string& reason) {
  {
    std::lock_guard<std::mutex> lock(shutdown_mutex_);
    if (shut_down_.exchange(true)) return;
    shutdown_reason_ = reason;
  }
  shutdown_callbacks_.call_all();
}

size_t Context::add_shutdown_callback(std::function<void()> callback) {
  return shutdown_callbacks_.add(std::move(callback));
}

void Context::remove_shutdown_callback(size_t id) { shutdown_callbacks_.remove(id); }

std::shared_ptr<Context> default_context() {
  // The one process-wide context, as rclcpp's default context.
  static std::shared_ptr<Context> context = Context::make();
  return context;
}

}  // namespace rtgnav
