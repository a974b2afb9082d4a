<?xml version="1.0" encoding="UTF-8"?>
<!-- The mission graph's DDS Security policy (SROS2's policy format, version 0.2.0): each
     component publishes and subscribes only what DESIGN.md's data flow gives it. Every
     node of a simulated-time graph reads /clock; ros_discovery_info (the ROS graph) is
     granted to every enclave by the generated permissions.

     One enclave per process: the five components each in their own (mission_split and
     mission_two_hosts), all five in /rtgnav/mission (mission_composed's container),
     all five and the evaluator in /rtgnav/mission_command (`rtgnav mission` on DDS: one
     process), and two for the tools: /rtgnav/evaluate (rtgnav evaluate: it watches and
     sends the goal) and /rtgnav/tools (rtgnav topic/node: reads everything, may send a
     goal). Make a keystore from it with
       rtgnav security generate_artifacts -k keystore -p config/security/policy.xml -->
<policy version="0.2.0" xmlns:xi="http://www.w3.org/2001/XInclude">
  <enclaves>
    <enclave path="/rtgnav/terrain_sim">
      <profiles>
        <xi:include href="profiles/terrain_sim.xml"/>
      </profiles>
    </enclave>
    <enclave path="/rtgnav/terrain_perception">
      <profiles>
        <xi:include href="profiles/terrain_perception.xml"/>
      </profiles>
    </enclave>
    <enclave path="/rtgnav/planner">
      <profiles>
        <xi:include href="profiles/planner.xml"/>
      </profiles>
    </enclave>
    <enclave path="/rtgnav/nmpc_tracker">
      <profiles>
        <xi:include href="profiles/nmpc_tracker.xml"/>
      </profiles>
    </enclave>
    <enclave path="/rtgnav/power_budget">
      <profiles>
        <xi:include href="profiles/power_budget.xml"/>
      </profiles>
    </enclave>
    <enclave path="/rtgnav/mission">
      <profiles>
        <xi:include href="profiles/terrain_sim.xml"/>
        <xi:include href="profiles/terrain_perception.xml"/>
        <xi:include href="profiles/planner.xml"/>
        <xi:include href="profiles/nmpc_tracker.xml"/>
        <xi:include href="profiles/power_budget.xml"/>
      </profiles>
    </enclave>
    <enclave path="/rtgnav/mission_command">
      <profiles>
        <xi:include href="profiles/terrain_sim.xml"/>
        <xi:include href="profiles/terrain_perception.xml"/>
        <xi:include href="profiles/planner.xml"/>
        <xi:include href="profiles/nmpc_tracker.xml"/>
        <xi:include href="profiles/power_budget.xml"/>
        <xi:include href="profiles/evaluate.xml"/>
      </profiles>
    </enclave>
    <enclave path="/rtgnav/evaluate">
      <profiles>
        <xi:include href="profiles/evaluate.xml"/>
      </profiles>
    </enclave>
    <enclave path="/rtgnav/tools">
      <profiles>
        <profile ns="/" node="rtgnav_tools">
          <topics publish="ALLOW">
            <topic>goal_pose</topic>
          </topics>
          <topics subscribe="ALLOW">
            <topic>/*</topic>
          </topics>
        </profile>
      </profiles>
    </enclave>
  </enclaves>
</policy>
