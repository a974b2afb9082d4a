// The ROS graph as ROS 2 tools see it. Each Context publishes its nodes and their
// endpoints on `ros_discovery_info` (rmw_dds_common/ParticipantEntitiesInfo, reliable,
// transient local, keep last 1) and reads everyone else's, and learns the DDS endpoints
// (topic and type of every reader and writer) from Fast DDS discovery. Together they
// answer `ros2 node list`, `ros2 topic list -t` and `ros2 topic info`.
#pragma once

#include <array>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <string>
#include <tuple>
#include <vector>

namespace rtgnav {

class Context;
using Gid = std::array<uint8_t, 16>;  // a DDS GUID: 12-byte prefix + 4-byte entity id
std::string to_string(const Gid& gid);

struct NodeName {
  std::string node_namespace;
  std::string name;
  std::string fully_qualified() const;
  bool operator<(const NodeName& o) const {
    return std::tie(node_namespace, name) < std::tie(o.node_namespace, o.name);
  }
  bool operator==(const NodeName& o) const {
    return node_namespace == o.node_namespace && name == o.name;
  }
};

struct EndpointInfo {
  Gid gid{};
  bool is_publisher = false;
  std::string topic_name;  // ROS name: "/chatter" (DDS "rt/chatter")
  std::string type_name;   // ROS name: "std_msgs/msg/String" (DDS "std_msgs::msg::dds_::String_")
  std::string reliability;  // "reliable" / "best_effort"
  std::string durability;   // "volatile" / "transient_local"
  NodeName node;            // empty name when no ros_discovery_info names its owner
  bool local = false;       // belongs to this Context
};

// "rt/a/b" -> "/a/b"; "" for DDS topics that are not ROS topics (rq/, rr/, ros_discovery_info, ...).
std::string ros_topic_from_dds(const std::string& dds_topic);
// "pkg::msg::dds_::Name_" -> "pkg/msg/Name"; other names unchanged.
std::string ros_type_from_dds(const std::string& dds_type);
// "pkg/msg/Name" -> "pkg::msg::dds_::Name_" (as fastddsgen -typeros2 names it).
std::string dds_type_from_ros(const std::string& ros_type);

class GraphCache {
 public:
  explicit GraphCache(Context& context);
  ~GraphCache();

  // Creates the ros_discovery_info writer and reader (once the participant exists).
  void start();

  // This context's own nodes and endpoints; each change republishes ros_discovery_info.
  void add_node(const NodeName& node);
  void remove_node(const NodeName& node);
  void add_endpoint(const NodeName& node, const EndpointInfo& endpoint);
  void remove_endpoint(const NodeName& node, const Gid& gid);

  // Fed by the participant listener (Fast DDS discovery of other participants' endpoints).
  void on_remote_endpoint(const EndpointInfo& endpoint, bool present);
  void on_remote_participant_gone(const std::array<uint8_t, 12>& guid_prefix);
  // Fed by the ros_discovery_info reader.
  void on_participant_entities(const Gid& participant, const std::vector<std::pair<NodeName, std::vector<Gid>>>& nodes);

  // Queries over the whole graph, this context included.
  std::vector<NodeName> node_names() const;
  std::map<std::string, std::set<std::string>> topic_names_and_types() const;
  std::vector<EndpointInfo> endpoints(const std::string& topic_name) const;
  size_t count_publishers(const std::string& topic_name) const;
  size_t count_subscribers(const std::string& topic_name) const;

  // A distinct id for an endpoint of a Context without DDS.
  Gid make_synthetic_gid();

  // Called (from a DDS thread) after any change; returns an id for removal.
  size_t add_change_callback(std::function<void()> callback);
  void remove_change_callback(size_t id);

 private:
  void publish_local_entities();
  void notify_change();
  NodeName owner_of(const Gid& gid) const;

  Context& context_;
  mutable std::mutex mutex_;
  std::mutex publish_mutex_;
  uint64_t synthetic_gid_count_ = 0;
  struct LocalNode {
    NodeName name;
    std::vector<Gid> readers, writers;
  };
  std::vector<LocalNode> local_nodes_;
  std::map<Gid, EndpointInfo> endpoints_;  // local and remote, by gid
  std::map<Gid, std::vector<std::pair<NodeName, std::vector<Gid>>>> remote_participants_;
  std::vector<std::pair<size_t, std::function<void()>>> change_callbacks_;
  size_t next_callback_id_ = 0;
  struct DiscoveryTopic;
  std::unique_ptr<DiscoveryTopic> discovery_;
};

}  // namespace rtgnav
