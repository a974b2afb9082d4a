// SROS2 policies to DDS permissions: name resolution and mangling worked by hand, the
// document's structure, XInclude, and errors that name the line.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "security_policy.hpp"

namespace fs = std::filesystem;
namespace sec = rtgnav_tools::security;

namespace {

fs::path write(const std::string& name, const std::string& text) {
  const fs::path dir = fs::temp_directory_path() / ("rtgnav_policy_" + std::to_string(getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / name) << text;
  return dir / name;
}

const char* kPolicy = R"(<?xml version="1.0" encoding="UTF-8"?>
<policy version="0.2.0" xmlns:xi="http://www.w3.org/2001/XInclude">
  <enclaves>
    <enclave path="/rover/planner">
      <profiles>
        <profile ns="/rover" node="planner">
          <topics publish="ALLOW">
            <topic>trajectory</topic>
            <topic>~/status</topic>
            <topic>/plan</topic>
          </topics>
          <topics subscribe="ALLOW"><topic>odom</topic></topics>
          <topics publish="DENY"><topic>/cmd_vel</topic></topics>
          <services reply="ALLOW"><service>~/get_parameters</service></services>
          <services request="ALLOW"><service>/map_server/load</service></services>
          <actions call="ALLOW"><action>/navigate</action></actions>
        </profile>
        <profile ns="/" node="helper">
          <topics publish="ALLOW"><topic>trajectory</topic><topic>/plan</topic></topics>
        </profile>
      </profiles>
    </enclave>
    <enclave path="/rover/server">
      <profiles>
        <profile ns="/" node="server">
          <actions execute="ALLOW"><action>navigate</action></actions>
        </profile>
      </profiles>
    </enclave>
  </enclaves>
</policy>
)";

TEST(SecurityPolicy, NamesResolveAgainstTheProfileAndAreMangledAsOnTheWire) {
  const auto enclaves = sec::read_policy(write("policy.xml", kPolicy).string());
  ASSERT_EQ(2u, enclaves.size());
  const sec::EnclavePermissions& planner = enclaves[0];
  EXPECT_EQ("/rover/planner", planner.enclave);
  // Sorted, the two profiles merged, "/plan" only once; the service server publishes its
  // replies, the client its requests; an action client publishes its three requests.
  const std::vector<std::string> publish = {
      "rq/map_server/loadRequest", "rq/navigate/_action/cancel_goalRequest", "rq/navigate/_action/get_resultRequest",
      "rq/navigate/_action/send_goalRequest", "rr/rover/planner/get_parametersReply", "rt/plan",
      "rt/rover/planner/status", "rt/rover/trajectory", "rt/trajectory"};
  EXPECT_EQ(publish, planner.allow_publish);
  const std::vector<std::string> subscribe = {
      "rq/rover/planner/get_parametersRequest", "rr/map_server/loadReply", "rr/navigate/_action/cancel_goalReply",
      "rr/navigate/_action/get_resultReply", "rr/navigate/_action/send_goalReply", "rt/navigate/_action/feedback",
      "rt/navigate/_action/status", "rt/rover/odom"};
  EXPECT_EQ(subscribe, planner.allow_subscribe);
  EXPECT_EQ(std::vector<std::string>{"rt/cmd_vel"}, planner.deny_publish);
  // The action server mirrors the client.
  const sec::EnclavePermissions& server = enclaves[1];
  EXPECT_EQ((std::vector<std::string>{"rr/navigate/_action/cancel_goalReply", "rr/navigate/_action/get_resultReply",
                                      "rr/navigate/_action/send_goalReply", "rt/navigate/_action/feedback",
                                      "rt/navigate/_action/status"}),
            server.allow_publish);
}

TEST(SecurityPolicy, ThePermissionsDocumentGrantsTheSubjectDenialsFirst) {
  const auto planner = sec::enclave_policy(write("policy.xml", kPolicy).string(), "/rover/planner");
  const std::string document = sec::permissions_document(planner, 42, "2026-01-01T00:00:00", "2036-01-01T00:00:00");
  EXPECT_NE(document.find("<grant name=\"/rover/planner\">"), std::string::npos);
  EXPECT_NE(document.find("<subject_name>CN=/rover/planner</subject_name>"), std::string::npos);
  EXPECT_NE(document.find("<not_before>2026-01-01T00:00:00</not_before>"), std::string::npos);
  EXPECT_NE(document.find("<id>42</id>"), std::string::npos);
  const auto deny = document.find("<deny_rule>"), allow = document.find("<allow_rule>");
  ASSERT_NE(deny, std::string::npos);
  ASSERT_NE(allow, std::string::npos);
  EXPECT_LT(deny, allow) << "the first matching rule decides: the denial must come first";
  EXPECT_LT(document.find("<topic>rt/cmd_vel</topic>"), allow);
  // ros_discovery_info (the ROS graph) is granted both ways.
  const std::string allow_rule = document.substr(allow);
  EXPECT_NE(allow_rule.find("<publish>\n          <topics>\n            <topic>ros_discovery_info</topic>"),
            std::string::npos) << allow_rule;
  EXPECT_NE(allow_rule.find("<subscribe>\n          <topics>\n            <topic>ros_discovery_info</topic>"),
            std::string::npos) << allow_rule;
  EXPECT_NE(document.find("<default>DENY</default>"), std::string::npos);
}

TEST(SecurityPolicy, XIncludeBringsInProfiles) {
  write("profile.xml", R"(<profile ns="/" node="talker"><topics publish="ALLOW"><topic>chatter</topic></topics></profile>)");
  const fs::path policy = write("including.xml", R"(<policy version="0.2.0" xmlns:xi="http://www.w3.org/2001/XInclude">
  <enclaves><enclave path="/talker"><profiles><xi:include href="profile.xml"/></profiles></enclave></enclaves>
</policy>)");
  const auto enclaves = sec::read_policy(policy.string());
  ASSERT_EQ(1u, enclaves.size());
  EXPECT_EQ(std::vector<std::string>{"rt/chatter"}, enclaves[0].allow_publish);
}

TEST(SecurityPolicy, TheShippedMissionPolicyGivesTheControllerAloneCmdVel) {
  const std::string policy = RTGNAV_CONFIG_DIR "/security/policy.xml";
  int publishers = 0;
  for (const auto& enclave : sec::read_policy(policy)) {
    const auto& publish = enclave.allow_publish;
    const bool publishes_cmd_vel = std::find(publish.begin(), publish.end(), "rt/cmd_vel") != publish.end();
    if (publishes_cmd_vel) {
      ++publishers;
      EXPECT_TRUE(enclave.enclave == "/rtgnav/nmpc_tracker" || enclave.enclave.rfind("/rtgnav/mission", 0) == 0)
          << enclave.enclave;
    }
  }
  EXPECT_EQ(3, publishers) << "the controller, the composed container, rtgnav mission";
}

void expect_error(const std::string& text, const std::string& expected) {
  const fs::path path = write("bad.xml", text);
  try {
    sec::read_policy(path.string());
    FAIL() << "accepted:\n" << text;
  } catch (const sec::PolicyError& error) {
    EXPECT_NE(std::string(error.what()).find(expected), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find(path.string()), std::string::npos) << error.what();
  }
}

TEST(SecurityPolicy, BadPoliciesAreErrorsNamingTheLine) {
  expect_error("<policy><enclaves>", ":1: ");  // not XML
  expect_error("<dds/>", "the root element must be <policy>");
  expect_error("<policy>\n<contexts/></policy>", ":2: unknown element <contexts>");
  expect_error("<policy><enclaves><enclave path=\"rel\"/></enclaves></policy>", "needs path=");
  expect_error(
      "<policy><enclaves><enclave path=\"/a\"><profiles>\n<profile ns=\"/\" node=\"n\">\n"
      "<topics publish=\"MAYBE\"><topic>x</topic></topics></profile></profiles></enclave></enclaves></policy>",
      ":3: publish=\"MAYBE\": the value is ALLOW or DENY");
  expect_error(
      "<policy><enclaves><enclave path=\"/a\"><profiles><profile ns=\"/\" node=\"n\">"
      "<topics reply=\"ALLOW\"><topic>x</topic></topics></profile></profiles></enclave></enclaves></policy>",
      "<topics> takes no reply=");
  expect_error("<policy><enclaves/></policy>", "the policy has no <enclave>");
  EXPECT_THROW(sec::enclave_policy(write("policy.xml", kPolicy).string(), "/nope"), sec::PolicyError);
}

}  // namespace
