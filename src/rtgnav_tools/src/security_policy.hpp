// SROS2 policy files (policy version 0.2.0) and the DDS permissions and governance
// documents made from them, as `ros2 security` makes them:
//
//   <policy version="0.2.0" xmlns:xi="http://www.w3.org/2001/XInclude">
//     <enclaves>
//       <enclave path="/rtgnav/planner">
//         <profiles>
//           <profile ns="/" node="planner">
//             <topics publish="ALLOW"> <topic>plan</topic> <topic>trajectory</topic> </topics>
//             <topics subscribe="ALLOW"> <topic>odom</topic> </topics>
//             <services reply="ALLOW"> <service>~/get_parameters</service> </services>
//             <actions call="ALLOW"> <action>/navigate</action> </actions>
//           </profile>
//         </profiles>
//       </enclave>
//     </enclaves>
//   </policy>
//
// Names resolve against the profile's ns and node ("~/x" is the node's private name) and
// are mangled as on the wire: topics "rt/...", service requests "rq/...Request" and replies
// "rr/...Reply", actions their five topics. XInclude is processed (libxml2), as SROS2 does.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace rtgnav_tools::security {

// A policy file that cannot be used: names the file, the line and what is wrong.
struct PolicyError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// One enclave's grant: DDS topic names, sorted and without repeats.
struct EnclavePermissions {
  std::string enclave;  // "/rtgnav/planner"
  std::vector<std::string> allow_publish, allow_subscribe, deny_publish, deny_subscribe;
};

// Every enclave of a policy file, in file order (one enclave's profiles merged).
std::vector<EnclavePermissions> read_policy(const std::string& path);

// The enclave `enclave` of `path`; a PolicyError listing the file's enclaves if it has none such.
EnclavePermissions enclave_policy(const std::string& path, const std::string& enclave);

// Permission to publish and subscribe every topic, service and action: what a new enclave
// gets until a policy says otherwise (SROS2's default policy).
EnclavePermissions allow_everything(const std::string& enclave);

// The DDS permissions document granting `permissions` to the subject "CN=<enclave>" on
// `domain_id` from `not_before` to `not_after` (ISO 8601 UTC, "2026-01-01T00:00:00"); it
// also allows ros_discovery_info, the topic rtgnav's and ROS 2's graph runs on.
std::string permissions_document(const EnclavePermissions& permissions, int domain_id, const std::string& not_before,
                                 const std::string& not_after);

// The governance document SROS2 writes: authenticated participants only, discovery,
// liveliness and every topic's data encrypted, access control on, on `domain_id`.
std::string governance_document(int domain_id);

}  // namespace rtgnav_tools::security
