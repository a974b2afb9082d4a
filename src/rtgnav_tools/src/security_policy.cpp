#include "security_policy.hpp"

#include <libxml/parser.h>
#include <libxml/tree.h>
#include <libxml/xinclude.h>

#include <algorithm>
#include <memory>
#include <sstream>

#include "joined.hpp"

namespace rtgnav_tools::security {
namespace {

using Document = std::unique_ptr<xmlDoc, decltype(&xmlFreeDoc)>;

std::string attribute(xmlNode* node, const char* name) {
  xmlChar* value = xmlGetProp(node, reinterpret_cast<const xmlChar*>(name));
  if (value == nullptr) return "";
  std::string text(reinterpret_cast<const char*>(value));
  xmlFree(value);
  return text;
}

std::string element_text(xmlNode* node) {
  xmlChar* value = xmlNodeGetContent(node);
  std::string text = value ? reinterpret_cast<const char*>(value) : "";
  xmlFree(value);
  const auto first = text.find_first_not_of(" \t\r\n");
  if (first == std::string::npos) return "";
  return text.substr(first, text.find_last_not_of(" \t\r\n") - first + 1);
}

std::string name_of(xmlNode* node) { return reinterpret_cast<const char*>(node->name); }

std::vector<xmlNode*> elements(xmlNode* parent) {
  std::vector<xmlNode*> children;
  for (xmlNode* child = parent->children; child != nullptr; child = child->next) {
    if (child->type == XML_ELEMENT_NODE) children.push_back(child);
  }
  return children;
}

class PolicyReader {
 public:
  explicit PolicyReader(std::string path) : path_(std::move(path)) {}

  std::vector<EnclavePermissions> read() {
    Document document(xmlReadFile(path_.c_str(), nullptr, XML_PARSE_NONET | XML_PARSE_NOERROR | XML_PARSE_NOWARNING),
                      xmlFreeDoc);
    if (!document) {
      const xmlError* error = xmlGetLastError();
      throw PolicyError(path_ + (error ? ":" + std::to_string(error->line) + ": " + trimmed(error->message)
                                       : ": cannot be read as XML"));
    }
    if (xmlXIncludeProcessFlags(document.get(), XML_PARSE_NONET | XML_PARSE_NOERROR) < 0) {
      const xmlError* error = xmlGetLastError();
      throw PolicyError(path_ + ": an xi:include failed" + (error ? ": " + trimmed(error->message) : std::string()));
    }
    xmlNode* root = xmlDocGetRootElement(document.get());
    if (root == nullptr || name_of(root) != "policy") fail(root, "the root element must be <policy>");
    std::vector<EnclavePermissions> enclaves;
    for (xmlNode* section : elements(root)) {
      if (name_of(section) != "enclaves") {
        fail(section, "unknown element <" + name_of(section) + "> in <policy> (known: enclaves; policy 0.1.0's " +
                          "<contexts> is now <enclaves>)");
      }
      for (xmlNode* enclave : elements(section)) {
        if (name_of(enclave) != "enclave") fail(enclave, "<enclaves> holds <enclave> elements only");
        enclaves.push_back(read_enclave(enclave));
      }
    }
    if (enclaves.empty()) fail(root, "the policy has no <enclave>");
    return enclaves;
  }

 private:
  [[noreturn]] void fail(xmlNode* node, const std::string& message) const {
    throw PolicyError(path_ + (node ? ":" + std::to_string(xmlGetLineNo(node)) : std::string()) + ": " + message);
  }

  static std::string trimmed(const char* message) {
    std::string text = message ? message : "";
    while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
    return text;
  }

  EnclavePermissions read_enclave(xmlNode* enclave) {
    EnclavePermissions permissions;
    permissions.enclave = attribute(enclave, "path");
    if (permissions.enclave.empty() || permissions.enclave.front() != '/') {
      fail(enclave, "an <enclave> needs path=\"/fully/qualified\" (got '" + permissions.enclave + "')");
    }
    for (xmlNode* profiles : elements(enclave)) {
      if (name_of(profiles) != "profiles") fail(profiles, "<enclave> holds <profiles> only");
      for (xmlNode* profile : elements(profiles)) {
        if (name_of(profile) != "profile") fail(profile, "<profiles> holds <profile> elements only");
        read_profile(profile, permissions);
      }
    }
    for (auto* list : {&permissions.allow_publish, &permissions.allow_subscribe, &permissions.deny_publish,
                       &permissions.deny_subscribe}) {
      std::sort(list->begin(), list->end());
      list->erase(std::unique(list->begin(), list->end()), list->end());
    }
    return permissions;
  }

  void read_profile(xmlNode* profile, EnclavePermissions& out) {
    const std::string ns = attribute(profile, "ns"), node = attribute(profile, "node");
    if (ns.empty() || ns.front() != '/') fail(profile, "a <profile> needs ns=\"/...\" (got '" + ns + "')");
    if (node.empty()) fail(profile, "a <profile> needs node=\"NAME\"");
    for (xmlNode* group : elements(profile)) {
      const std::string kind = name_of(group);
      const std::string item = kind == "topics" ? "topic" : kind == "services" ? "service" : kind == "actions" ? "action" : "";
      if (item.empty()) fail(group, "unknown element <" + kind + "> in <profile> (known: topics, services, actions)");
      std::vector<std::string> names;
      for (xmlNode* entry : elements(group)) {
        if (name_of(entry) != item) fail(entry, "<" + kind + "> holds <" + item + "> elements only");
        names.push_back(resolved(entry, element_text(entry), ns, node));
      }
      bool any_access = false;
      for (xmlAttr* access = group->properties; access != nullptr; access = access->next) {
        const std::string verb = reinterpret_cast<const char*>(access->name);
        const std::string value = attribute(group, verb.c_str());
        if (value != "ALLOW" && value != "DENY") fail(group, verb + "=\"" + value + "\": the value is ALLOW or DENY");
        add(group, kind, verb, names, value == "ALLOW" ? out.allow_publish : out.deny_publish,
            value == "ALLOW" ? out.allow_subscribe : out.deny_subscribe);
        any_access = true;
      }
      if (!any_access) fail(group, "<" + kind + "> gives no access (publish=, subscribe=, reply=, request=, call=, execute=)");
    }
  }

  // ROS name resolution, as the policy's profile sees it: "/a" absolute, "~/a" private, "a" in ns.
  std::string resolved(xmlNode* entry, const std::string& name, const std::string& ns, const std::string& node) {
    if (name.empty()) fail(entry, "an empty name");
    if (name.find_first_of("<>&\"' \t\r\n") != std::string::npos) fail(entry, "'" + name + "' is not a ROS name");
    const std::string prefix = ns.back() == '/' ? ns : ns + "/";
    if (name.front() == '/') return name;
    if (name.front() == '~') return prefix + node + name.substr(1);
    return prefix + name;
  }

  void add(xmlNode* group, const std::string& kind, const std::string& verb, const std::vector<std::string>& names,
           std::vector<std::string>& publish, std::vector<std::string>& subscribe) {
    static const char* kActionServices[] = {"cancel_goal", "get_result", "send_goal"};
    for (const std::string& name : names) {
      if (kind == "topics" && verb == "publish") {
        publish.push_back("rt" + name);
      } else if (kind == "topics" && verb == "subscribe") {
        subscribe.push_back("rt" + name);
      } else if (kind == "services" && (verb == "reply" || verb == "request")) {
        const bool server = verb == "reply";
        (server ? publish : subscribe).push_back("rr" + name + "Reply");
        (server ? subscribe : publish).push_back("rq" + name + "Request");
      } else if (kind == "actions" && (verb == "call" || verb == "execute")) {
        const bool server = verb == "execute";
        for (const char* service : kActionServices) {
          (server ? subscribe : publish).push_back("rq" + name + "/_action/" + service + "Request");
          (server ? publish : subscribe).push_back("rr" + name + "/_action/" + service + "Reply");
        }
        for (const char* topic : {"feedback", "status"}) {
          (server ? publish : subscribe).push_back("rt" + name + "/_action/" + topic);
        }
      } else {
        fail(group, "<" + kind + "> takes no " + verb + "= (topics: publish, subscribe; services: reply, request; " +
                        "actions: call, execute)");
      }
    }
  }

  std::string path_;
};

void write_rule(std::ostringstream& out, const char* rule, int domain_id, const std::vector<std::string>& publish,
                const std::vector<std::string>& subscribe) {
  out << "      <" << rule << ">\n        <domains>\n          <id>" << domain_id << "</id>\n        </domains>\n";
  for (const auto& [verb, topics] : {std::pair<const char*, const std::vector<std::string>*>{"publish", &publish},
                                     {"subscribe", &subscribe}}) {
    if (topics->empty()) continue;
    out << "        <" << verb << ">\n          <topics>\n";
    for (const std::string& topic : *topics) out << "            <topic>" << topic << "</topic>\n";
    out << "          </topics>\n        </" << verb << ">\n";
  }
  out << "      </" << rule << ">\n";
}

std::vector<std::string> with_discovery_topic(std::vector<std::string> topics) {
  topics.insert(std::lower_bound(topics.begin(), topics.end(), "ros_discovery_info"), "ros_discovery_info");
  topics.erase(std::unique(topics.begin(), topics.end()), topics.end());
  return topics;
}

}  // namespace

std::vector<EnclavePermissions> read_policy(const std::string& path) { return PolicyReader(path).read(); }

EnclavePermissions enclave_policy(const std::string& path, const std::string& enclave) {
  std::vector<std::string> names;
  for (EnclavePermissions& permissions : read_policy(path)) {
    if (permissions.enclave == enclave) return permissions;
    names.push_back(permissions.enclave);
  }
  throw PolicyError(path + ": no <enclave path=\"" + enclave + "\"> (it has: " + joined(names) + ")");
}

EnclavePermissions allow_everything(const std::string& enclave) {
  EnclavePermissions permissions;
  permissions.enclave = enclave;
  permissions.allow_publish = {"rq/*", "rr/*", "rt/*"};
  permissions.allow_subscribe = permissions.allow_publish;
  return permissions;
}

std::string permissions_document(const EnclavePermissions& permissions, int domain_id, const std::string& not_before,
                                 const std::string& not_after) {
  std::ostringstream out;
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      << "<dds xmlns:xsi=\"http://www.w3.org/2001/XMLSchema-instance\" "
      << "xsi:noNamespaceSchemaLocation=\"http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_permissions.xsd\">\n"
      << "  <permissions>\n    <grant name=\"" << permissions.enclave << "\">\n"
      << "      <subject_name>CN=" << permissions.enclave << "</subject_name>\n"
      << "      <validity>\n        <not_before>" << not_before << "</not_before>\n        <not_after>" << not_after
      << "</not_after>\n      </validity>\n";
  // Rules apply in order, the first that matches decides: denials first, as SROS2 writes them.
  if (!permissions.deny_publish.empty() || !permissions.deny_subscribe.empty()) {
    write_rule(out, "deny_rule", domain_id, permissions.deny_publish, permissions.deny_subscribe);
  }
  write_rule(out, "allow_rule", domain_id, with_discovery_topic(permissions.allow_publish),
             with_discovery_topic(permissions.allow_subscribe));
  out << "      <default>DENY</default>\n    </grant>\n  </permissions>\n</dds>\n";
  return out.str();
}

std::string governance_document(int domain_id) {
  std::ostringstream out;
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      << "<dds xmlns:xsi=\"http://www.w3.org/2001/XMLSchema-instance\" "
      << "xsi:noNamespaceSchemaLocation=\"http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_governance.xsd\">\n"
      << "  <domain_access_rules>\n    <domain_rule>\n      <domains>\n        <id>" << domain_id
      << "</id>\n      </domains>\n"
      << "      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>\n"
      << "      <enable_join_access_control>true</enable_join_access_control>\n"
      << "      <discovery_protection_kind>ENCRYPT</discovery_protection_kind>\n"
      << "      <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>\n"
      << "      <rtps_protection_kind>ENCRYPT</rtps_protection_kind>\n"
      << "      <topic_access_rules>\n        <topic_rule>\n          <topic_expression>*</topic_expression>\n"
      << "          <enable_discovery_protection>true</enable_discovery_protection>\n"
      << "          <enable_liveliness_protection>true</enable_liveliness_protection>\n"
      << "          <enable_read_access_control>true</enable_read_access_control>\n"
      << "          <enable_write_access_control>true</enable_write_access_control>\n"
      << "          <metadata_protection_kind>ENCRYPT</metadata_protection_kind>\n"
      << "          <data_protection_kind>ENCRYPT</data_protection_kind>\n"
      << "        </topic_rule>\n      </topic_access_rules>\n    </domain_rule>\n  </domain_access_rules>\n</dds>\n";
  return out.str();
}

}  // namespace rtgnav_tools::security
