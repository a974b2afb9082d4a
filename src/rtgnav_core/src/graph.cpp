#include "rtgnav_core/graph.hpp"

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>

#include <algorithm>
#include <cstdio>

#include "dds_guid.hpp"
#include "dds_qos.hpp"
#include "humble_discovery_info_type.hpp"
#include "rmw_dds_common/msg/participant_entities_info.hpp"
#include "rtgnav_core/context.hpp"

namespace fdds = eprosima::fastdds::dds;

namespace rtgnav {

std::string to_string(const Gid& gid) {
  std::string text;
  char byte[4];
  for (size_t i = 0; i < gid.size(); ++i) {
    std::snprintf(byte, sizeof(byte), i == 0 ? "%02x" : ".%02x", gid[i]);
    text += byte;
  }
  return text;
}

std::string NodeName::fully_qualified() const {
  return node_namespace == "/" ? "/" + name : node_namespace + "/" + name;
}

std::string ros_topic_from_dds(const std::string& dds_topic) {
  return dds_topic.rfind("rt/", 0) == 0 ? dds_topic.substr(2) : "";
}

std::string ros_type_from_dds(const std::string& dds_type) {
  const std::string marker = "::dds_::";
  const size_t at = dds_type.find(marker);
  if (at == std::string::npos || dds_type.empty() || dds_type.back() != '_') return dds_type;
  std::string package_and_kind = dds_type.substr(0, at);  // "pkg::msg"
  const size_t separator = package_and_kind.find("::");
  if (separator != std::string::npos) package_and_kind.replace(separator, 2, "/");
  return package_and_kind + "/" + dds_type.substr(at + marker.size(), dds_type.size() - at - marker.size() - 1);
}

std::string dds_type_from_ros(const std::string& ros_type) {
  const size_t first = ros_type.find('/'), last = ros_type.rfind('/');
  if (first == std::string::npos || first == last) return ros_type;
  return ros_type.substr(0, first) + "::" + ros_type.substr(first + 1, last - first - 1) + "::dds_::" +
         ros_type.substr(last + 1) + "_";
}

// The ros_discovery_info writer and reader of one Context.
struct GraphCache::DiscoveryTopic : fdds::DataReaderListener {
  explicit DiscoveryTopic(GraphCache& graph) : graph(graph) {}
  void on_data_available(fdds::DataReader* data_reader) override {
    rmw_dds_common::msg::ParticipantEntitiesInfo info;
    fdds::SampleInfo sample;
    while (data_reader->take_next_sample(&info, &sample) == eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
      if (!sample.valid_data) continue;
      Gid participant{};
      std::copy(info.gid().data().begin(), info.gid().data().end(), participant.begin());
      if (guid_prefix_of(participant) == own_prefix) continue;
      std::vector<std::pair<NodeName, std::vector<Gid>>> nodes;
      for (const auto& node : info.node_entities_info_seq()) {
        std::vector<Gid> gids;
        for (const auto* seq : {&node.reader_gid_seq(), &node.writer_gid_seq()}) {
          for (const auto& gid : *seq) {
            Gid copy{};
            std::copy(gid.data().begin(), gid.data().end(), copy.begin());
            gids.push_back(copy);
          }
        }
        nodes.push_back({NodeName{node.node_namespace().to_string(), node.node_name().to_string()},
                         std::move(gids)});
      }
      graph.on_participant_entities(participant, nodes);
    }
  }
  GraphCache& graph;
  std::array<uint8_t, 12> own_prefix{};
  Gid participant_gid{};
  fdds::DataWriter* writer = nullptr;
  fdds::DataReader* reader = nullptr;
};

GraphCache::GraphCache(Context& context) : context_(context) {}

GraphCache::~GraphCache() {
  if (discovery_ && context_.participant() != nullptr) {
    if (discovery_->reader) {
      discovery_->reader->set_listener(nullptr);
      context_.dds_subscriber()->delete_datareader(discovery_->reader);
    }
    if (discovery_->writer) context_.dds_publisher()->delete_datawriter(discovery_->writer);
  }
}

void GraphCache::start() {
  using Support = MessageTypeSupport<rmw_dds_common::msg::ParticipantEntitiesInfo>;
  const bool humble = context_.gid_size() == HumbleParticipantEntitiesInfoType::kGidSize;
  auto* topic = context_.topic_for("ros_discovery_info", Support::dds_type_name(), [humble] {
    return humble ? static_cast<eprosima::fastdds::dds::TopicDataType*>(new HumbleParticipantEntitiesInfoType())
                  : new RefusingMalformed<Support::PubSubType>();
  });
  // As rmw_dds_common: reliable, transient local, keep last 1.
  const QoS qos = TransientLocalQoS(1);
  auto discovery = std::make_unique<DiscoveryTopic>(*this);
  discovery->participant_gid = to_gid(context_.participant()->guid());
  discovery->own_prefix = guid_prefix_of(discovery->participant_gid);
  discovery->writer = context_.dds_publisher()->create_datawriter(topic, to_writer_qos(qos));
  discovery->reader = context_.dds_subscriber()->create_datareader(
      topic, to_reader_qos(qos), discovery.get(), fdds::StatusMask::data_available());
  {
    // Fast DDS's discovery thread reads it (on_remote_endpoint) from the participant's creation
    // on: handed over whole, under the lock (ThreadSanitizer found it written as it was read).
    std::lock_guard<std::mutex> lock(mutex_);
    discovery_ = std::move(discovery);
  }
  if (discovery_->writer == nullptr || discovery_->reader == nullptr) {
    throw ContextError("cannot create the ros_discovery_info writer and reader");
  }
  publish_local_entities();
}

Gid GraphCache::make_synthetic_gid() {
  // Endpoints of a Context without DDS still need distinct ids in the graph.
  std::lock_guard<std::mutex> lock(mutex_);
  Gid gid;
  gid.fill(0xff);
  const uint64_t id = ++synthetic_gid_count_;
  for (int i = 0; i < 8; ++i) gid[8 + i] = static_cast<uint8_t>(id >> (8 * i));
  return gid;
}

void GraphCache::add_node(const NodeName& node) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    local_nodes_.push_back({node, {}, {}});
  }
  publish_local_entities();
  notify_change();
}

void GraphCache::remove_node(const NodeName& node) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    // Two nodes may share a name (ROS 2 allows it, with a warning): remove one.
    auto found = std::find_if(local_nodes_.begin(), local_nodes_.end(),
                              [&](const LocalNode& n) { return n.name == node; });
    if (found != local_nodes_.end()) local_nodes_.erase(found);
  }
  publish_local_entities();
  notify_change();
}

void GraphCache::add_endpoint(const NodeName& node, const EndpointInfo& endpoint) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    endpoints_[endpoint.gid] = endpoint;
    for (auto& local : local_nodes_) {
      if (local.name == node) {
        (endpoint.is_publisher ? local.writers : local.readers).push_back(endpoint.gid);
        break;
      }
    }
  }
  publish_local_entities();
  notify_change();
}

void GraphCache::remove_endpoint(const NodeName& node, const Gid& gid) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    endpoints_.erase(gid);
    for (auto& local : local_nodes_) {
      if (!(local.name == node)) continue;
      for (auto* gids : {&local.readers, &local.writers}) {
        gids->erase(std::remove(gids->begin(), gids->end(), gid), gids->end());
      }
    }
  }
  publish_local_entities();
  notify_change();
}

void GraphCache::on_remote_endpoint(const EndpointInfo& endpoint, bool present) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (discovery_ && guid_prefix_of(endpoint.gid) == discovery_->own_prefix) return;
    if (present) {
      EndpointInfo ros = endpoint;
      ros.topic_name = ros_topic_from_dds(endpoint.topic_name);
      if (ros.topic_name.empty()) return;  // not a ROS topic (ros_discovery_info, ...)
      ros.type_name = ros_type_from_dds(endpoint.type_name);
      endpoints_[endpoint.gid] = ros;
    } else {
      endpoints_.erase(endpoint.gid);
    }
  }
  notify_change();
}

void GraphCache::on_remote_participant_gone(const std::array<uint8_t, 12>& guid_prefix) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (auto it = remote_participants_.begin(); it != remote_participants_.end();) {
      it = guid_prefix_of(it->first) == guid_prefix ? remote_participants_.erase(it) : std::next(it);
    }
    for (auto it = endpoints_.begin(); it != endpoints_.end();) {
      it = guid_prefix_of(it->first) == guid_prefix ? endpoints_.erase(it) : std::next(it);
    }
  }
  notify_change();
}

void GraphCache::on_participant_entities(const Gid& participant,
                                         const std::vector<std::pair<NodeName, std::vector<Gid>>>& nodes) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    remote_participants_[participant] = nodes;
  }
  notify_change();
}

void GraphCache::publish_local_entities() {
  if (!discovery_ || discovery_->writer == nullptr) return;
  rmw_dds_common::msg::ParticipantEntitiesInfo info;
  std::copy(discovery_->participant_gid.begin(), discovery_->participant_gid.end(),
            info.gid().data().begin());
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (const auto& node : local_nodes_) {
      rmw_dds_common::msg::NodeEntitiesInfo entry;
      entry.node_namespace(node.name.node_namespace);
      entry.node_name(node.name.name);
      for (const auto& gid : node.readers) {
        rmw_dds_common::msg::Gid dds_gid;
        std::copy(gid.begin(), gid.end(), dds_gid.data().begin());
        entry.reader_gid_seq().push_back(dds_gid);
      }
      for (const auto& gid : node.writers) {
        rmw_dds_common::msg::Gid dds_gid;
        std::copy(gid.begin(), gid.end(), dds_gid.data().begin());
        entry.writer_gid_seq().push_back(dds_gid);
      }
      info.node_entities_info_seq().push_back(entry);
    }
  }
  std::lock_guard<std::mutex> lock(publish_mutex_);  // samples leave in the order they were built
  discovery_->writer->write(&info);
}

NodeName GraphCache::owner_of(const Gid& gid) const {
  for (const auto& node : local_nodes_) {
    for (const auto* gids : {&node.readers, &node.writers}) {
      if (std::find(gids->begin(), gids->end(), gid) != gids->end()) return node.name;
    }
  }
  for (const auto& participant : remote_participants_) {
    for (const auto& node : participant.second) {
      if (std::find(node.second.begin(), node.second.end(), gid) != node.second.end()) return node.first;
    }
  }
  return {};
}

std::vector<NodeName> GraphCache::node_names() const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<NodeName> names;
  for (const auto& node : local_nodes_) names.push_back(node.name);
  for (const auto& participant : remote_participants_) {
    for (const auto& node : participant.second) names.push_back(node.first);
  }
  std::sort(names.begin(), names.end());
  return names;
}

std::map<std::string, std::set<std::string>> GraphCache::topic_names_and_types() const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::map<std::string, std::set<std::string>> topics;
  for (const auto& entry : endpoints_) topics[entry.second.topic_name].insert(entry.second.type_name);
  return topics;
}

std::vector<EndpointInfo> GraphCache::endpoints(const std::string& topic_name) const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<EndpointInfo> result;
  for (const auto& entry : endpoints_) {
    if (entry.second.topic_name != topic_name) continue;
    EndpointInfo endpoint = entry.second;
    endpoint.node = owner_of(entry.first);
    result.push_back(endpoint);
  }
  return result;
}

size_t GraphCache::count_publishers(const std::string& topic_name) const {
  std::lock_guard<std::mutex> lock(mutex_);
  return std::count_if(endpoints_.begin(), endpoints_.end(), [&](const auto& entry) {
    return entry.second.is_publisher && entry.second.topic_name == topic_name;
  });
}

size_t GraphCache::count_subscribers(const std::string& topic_name) const {
  std::lock_guard<std::mutex> lock(mutex_);
  return std::count_if(endpoints_.begin(), endpoints_.end(), [&](const auto& entry) {
    return !entry.second.is_publisher && entry.second.topic_name == topic_name;
  });
}

size_t GraphCache::add_change_callback(std::function<void()> callback) {
  std::lock_guard<std::mutex> lock(mutex_);
  change_callbacks_.emplace_back(next_callback_id_, std::move(callback));
  return next_callback_id_++;
}

void GraphCache::remove_change_callback(size_t id) {
  std::lock_guard<std::mutex> lock(mutex_);
  change_callbacks_.erase(std::remove_if(change_callbacks_.begin(), change_callbacks_.end(),
                                         [id](const auto& e) { return e.first == id; }),
                          change_callbacks_.end());
}

void GraphCache::notify_change() {
  std::vector<std::function<void()>> callbacks;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (const auto& entry : change_callbacks_) callbacks.push_back(entry.second);
  }
  for (const auto& callback : callbacks) callback();
}

}  // namespace rtgnav
