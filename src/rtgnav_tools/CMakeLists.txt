cmake_minimum_required(VERSION 3.16)
project(rtgnav_tools CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra)

find_package(rtgnav_cmake REQUIRED)
find_package(rtgnav_perception REQUIRED)
find_package(rtgnav_sim REQUIRED)
find_package(rtgnav_terrain REQUIRED)
find_package(rtgnav_planner REQUIRED)
find_package(rtgnav_power REQUIRED)
find_package(rtgnav_nmpc REQUIRED)
find_package(rtgnav_core REQUIRED)
find_package(rtgnav_msgs REQUIRED)
find_package(geometry_msgs REQUIRED)
find_package(nav_msgs REQUIRED)
find_package(CLI11 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(OpenSSL REQUIRED)
find_package(LibXml2 REQUIRED)

# The subcommands as a static library: the executable and the tests link the same code.
add_library(rtgnav_tools_commands STATIC src/bench_perception.cpp src/bench_planner.cpp src/bench_nmpc.cpp
  src/bench_endurance.cpp
  src/plan_command.cpp src/planner_map.cpp src/scenario_world.cpp src/mission_command.cpp src/mission_runner.cpp src/mission_recorder.cpp
  src/mission_evaluator.cpp src/report_command.cpp src/graph_session.cpp src/topic_command.cpp src/node_command.cpp
  src/launch_file.cpp src/process_supervisor.cpp src/launch_command.cpp
  src/keystore.cpp src/security_policy.cpp src/security_command.cpp)
target_include_directories(rtgnav_tools_commands PUBLIC src)
target_link_libraries(rtgnav_tools_commands PUBLIC rtgnav_perception::rtgnav_perception rtgnav_sim::rtgnav_sim
  rtgnav_terrain::rtgnav_terrain rtgnav_planner::rtgnav_planner rtgnav_power::rtgnav_power rtgnav_nmpc::rtgnav_nmpc
  rtgnav_core::rtgnav_core rtgnav_msgs::rtgnav_msgs geometry_msgs::geometry_msgs nav_msgs::nav_msgs yaml-cpp
  OpenSSL::Crypto LibXml2::LibXml2)
add_executable(rtgnav src/main.cpp)
target_link_libraries(rtgnav PRIVATE rtgnav_tools_commands CLI11::CLI11)
install(TARGETS rtgnav DESTINATION bin)
install(PROGRAMS scripts/rtgnav_report.py DESTINATION share/${PROJECT_NAME})
install(FILES package.xml DESTINATION share/${PROJECT_NAME})

include(CTest)
if(BUILD_TESTING)
  rtgnav_compile_tests_at_o1()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_executable(test_launch_file test/test_launch_file.cpp)
  target_link_libraries(test_launch_file PRIVATE rtgnav_tools_commands GTest::gtest_main)
  gtest_discover_tests(test_launch_file DISCOVERY_MODE PRE_TEST)
  add_executable(test_security test/test_security_policy.cpp test/test_keystore.cpp)
  target_link_libraries(test_security PRIVATE rtgnav_tools_commands GTest::gtest_main)
  target_compile_definitions(test_security PRIVATE RTGNAV_CONFIG_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../config")
  gtest_discover_tests(test_security DISCOVERY_MODE PRE_TEST PROPERTIES ENVIRONMENT "ROS_LOCALHOST_ONLY=1")
  add_executable(test_mission test/test_mission_evaluator.cpp test/test_mission_end_to_end.cpp)
  target_link_libraries(test_mission PRIVATE rtgnav_tools_commands GTest::gtest_main)
  target_compile_definitions(test_mission PRIVATE
    RTGNAV_SCENARIO_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../config/scenarios"
    RTGNAV_REPORT_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/scripts/rtgnav_report.py")
  # Composed missions: the longest, MissionEndToEnd.TheBatteryStaysAboveItsReserve... (123.5 s
  # of simulated time), takes 72 s here, and ran past 600 s under ThreadSanitizer.
  set(mission_test_timeout_s 600)
  if(RTGNAV_SANITIZE STREQUAL "thread")
    set(mission_test_timeout_s 2400)
  endif()
  gtest_discover_tests(test_mission DISCOVERY_MODE PRE_TEST PROPERTIES ENVIRONMENT "ROS_LOCALHOST_ONLY=1"
    TIMEOUT ${mission_test_timeout_s})
  # The command runs: a one-scan benchmark exits 0 and prints its JSON.
  add_test(NAME rtgnav_bench_perception_json COMMAND rtgnav bench perception --json --scans 1)
  set_tests_properties(rtgnav_bench_perception_json PROPERTIES
    PASS_REGULAR_EXPRESSION "\"insert_0.2m_median_ms\": [0-9.]+" TIMEOUT 120)
  add_test(NAME rtgnav_bench_nmpc_json COMMAND rtgnav bench nmpc --json)
  set_tests_properties(rtgnav_bench_nmpc_json PROPERTIES
    PASS_REGULAR_EXPRESSION "\"np20_median_ms\": [0-9.]+.*\"np40_p99_ms\": [0-9.]+" TIMEOUT 300)
  # Two minutes of simulated driving back and forth: every leg driven, every /power/measured
  # sample booked (exit 0; 3 otherwise), and at least one leg done.
  add_test(NAME rtgnav_bench_endurance_short
    COMMAND rtgnav bench endurance "${CMAKE_CURRENT_SOURCE_DIR}/../../config/scenarios/endurance_loop.yaml"
            --sim-hours 0.034 --rss-period 30 --json)
  set_tests_properties(rtgnav_bench_endurance_short PROPERTIES FAIL_REGULAR_EXPRESSION "\"legs\": [01]," TIMEOUT 300
    ENVIRONMENT "ROS_LOCALHOST_ONLY=1")
  add_test(NAME rtgnav_unknown_command COMMAND rtgnav frobnicate)
  set_tests_properties(rtgnav_unknown_command PROPERTIES WILL_FAIL TRUE)
  # rtgnav plan on the short scenario: JSON for the three modes.
  add_test(NAME rtgnav_plan_short_crater_json
    COMMAND rtgnav plan "${CMAKE_CURRENT_SOURCE_DIR}/../../config/scenarios/short_crater.yaml" --planner all --json)
  set_tests_properties(rtgnav_plan_short_crater_json PROPERTIES
    PASS_REGULAR_EXPRESSION "\"planner\": \"speedcap\"" TIMEOUT 300)
endif()
