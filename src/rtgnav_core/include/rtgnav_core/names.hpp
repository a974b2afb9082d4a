// ROS 2 names: validation, expansion and remapping of node names, namespaces and topic
// names, exactly as rcl/rmw do it (rcl_validate_topic_name, rcl_expand_topic_name,
// rmw_validate_node_name, rmw_validate_namespace, rmw_validate_full_topic_name, rcl
// remap rules). Pure functions: no DDS, no global state.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace rtgnav {

// Thrown for an invalid name; what() names the name, what kind of name it is, and why,
// e.g. "invalid topic name 'foo//bar': must not contain repeated '/' (at index 4)".
struct NameError : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

// Node name (rmw_validate_node_name): non-empty, [A-Za-z0-9_] only, must not start with a
// digit, at most 255 chars.
void validate_node_name(const std::string& node_name);

// Fully qualified namespace (rmw_validate_namespace): "/" or "/a/b"; no trailing '/', no "//",
// tokens [A-Za-z0-9_] not starting with a digit, at most 245 chars.
void validate_namespace(const std::string& node_namespace);

// A topic name as the user wrote it, before expansion (rcl_validate_topic_name): relative,
// absolute, "~", "~/x", substitutions "{name}". Also rejects "//", which could never expand
// to a valid name.
void validate_topic_name(const std::string& topic_name);

// An expanded topic name (rmw_validate_full_topic_name): "/a/b", at most 247 chars (255
// less 8 reserved for DDS prefixes such as "rt").
void validate_full_topic_name(const std::string& topic_name);

// Namespace as a node is given it: "" -> "/", "ns" -> "/ns" (rclcpp prepends '/'),
// then validated as a fully qualified namespace ("/" or "/a/b": no trailing '/', no "//",
// tokens [A-Za-z0-9_] not starting with a digit). Returns the normalised namespace.
std::string normalize_namespace(const std::string& node_namespace);

// "/ns" + "node" -> "/ns/node"; "/" + "node" -> "/node".
std::string fully_qualified_node_name(const std::string& node_namespace, const std::string& node_name);

// Validates a topic name as the user wrote it (relative, absolute, "~", "~/x",
// substitutions {node} {ns} {namespace}), then expands it against the node and validates
// the result as a fully qualified topic name. Throws NameError.
//   expand_topic_name("chatter", "talker", "/ns")  -> "/ns/chatter"
//   expand_topic_name("~/state", "talker", "/ns")  -> "/ns/talker/state"
//   expand_topic_name("/abs", "talker", "/ns")     -> "/abs"
std::string expand_topic_name(const std::string& topic_name, const std::string& node_name,
                              const std::string& node_namespace);

// One remapping rule from the command line or a launch file (rcl syntax):
//   "from:=to", "node_name:from:=to", "__node:=new_name", "__ns:=/new_ns",
//   "node_name:__node:=new_name", "node_name:__ns:=/new_ns".
struct RemapRule {
  enum class Kind { Topic, NodeName, Namespace };
  Kind kind = Kind::Topic;
  std::string node_name;  // empty: applies to every node
  std::string from;       // Topic: the match name as written (expanded at match time); else empty
  std::string to;         // Topic: the replacement as written; NodeName/Namespace: the new value
};

// Parses one rule with rcl's grammar; throws NameError naming the rule text on a syntax
// error or an invalid name. Names are tokens [A-Za-z_][A-Za-z0-9_]* (no "__" inside) joined
// by '/', optionally starting with '/' or "~/"; no substitutions, wildcards or
// backreferences. "rostopic://" is accepted and dropped; "rosservice://" is rejected
// (rtgnav has no services). "__name" is accepted as an alias of "__node".
RemapRule parse_remap_rule(const std::string& rule_text);

// Applies the first matching Topic rule to an already expanded topic name: a rule matches
// when its node_name is empty or equals node_name, and its `from`, expanded against the
// node, equals expanded_topic_name; the result is `to` expanded against the node.
// node_name / node_namespace are the node's final ones (after __node / __ns), as rcl
// passes rcl_node_get_name() to rcl_remap_topic_name().
std::string remap_topic_name(const std::string& expanded_topic_name,
                             const std::vector<RemapRule>& rules, const std::string& node_name,
                             const std::string& node_namespace);

// The node's name / namespace after the first matching NodeName / Namespace rule
// (rules prefixed with a node name match the node's original name).
std::string remap_node_name(const std::string& node_name, const std::vector<RemapRule>& rules);
std::string remap_namespace(const std::string& node_namespace, const std::string& original_node_name,
                            const std::vector<RemapRule>& rules);

// DDS topic of a ROS topic: "/a/b" -> "rt/a/b". Throws NameError unless the name passes
// validate_full_topic_name.
std::string dds_topic_name(const std::string& fully_qualified_topic_name);

}  // namespace rtgnav
