cmake_minimum_required(VERSION 3.16)
project(rtgnav_tests CXX)

install(FILES package.xml DESTINATION share/${PROJECT_NAME})

include(CTest)
if(NOT BUILD_TESTING)
  return()
endif()
find_package(rtgnav_cmake REQUIRED)
rtgnav_compile_tests_at_o1()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(GTest REQUIRED)
include(GoogleTest)

include("${CMAKE_CURRENT_SOURCE_DIR}/interface_packages.cmake")
set(interface_targets)
foreach(pkg IN LISTS interface_packages)
  find_package(${pkg} REQUIRED)
  list(APPEND interface_targets ${pkg}::${pkg})
endforeach()
find_package(rtgnav_core REQUIRED)  # rtgnav_core/refusing_malformed.hpp in the type table

# One table entry per generated type, from each package's own message list, so the
# type-name test covers every type any interface package declares.
set(type_table_includes "")
set(type_table_entries "")
foreach(pkg IN LISTS interface_packages)
  foreach(msg IN LISTS ${pkg}_MESSAGES)
    string(APPEND type_table_includes "#include \"${pkg}/msg/${msg}PubSubTypes.h\"\n")
    string(APPEND type_table_entries
      "    {\"${pkg}\", \"${msg}\", [] { return std::unique_ptr<TopicDataType>(new ${pkg}::msg::${msg}PubSubType()); },\n"
      "     [] { return std::unique_ptr<TopicDataType>(new rtgnav::RefusingMalformed<${pkg}::msg::${msg}PubSubType>()); }},\n")
  endforeach()
endforeach()
configure_file(interfaces/all_interface_types.cpp.in
               "${CMAKE_CURRENT_BINARY_DIR}/all_interface_types.cpp" @ONLY)

add_executable(test_interfaces
  interfaces/test_cdr_bytes.cpp
  interfaces/test_type_names.cpp
  interfaces/test_rtgnav_msgs_roundtrip.cpp
  "${CMAKE_CURRENT_BINARY_DIR}/all_interface_types.cpp")
target_include_directories(test_interfaces PRIVATE interfaces)
target_link_libraries(test_interfaces PRIVATE ${interface_targets} rtgnav_core::rtgnav_core GTest::gtest_main)
gtest_discover_tests(test_interfaces DISCOVERY_MODE PRE_TEST)

# Malformed bytes for every type (its own process: it caps its address space).
add_executable(test_malformed_cdr interfaces/test_malformed_cdr.cpp "${CMAKE_CURRENT_BINARY_DIR}/all_interface_types.cpp")
target_include_directories(test_malformed_cdr PRIVATE interfaces)
target_link_libraries(test_malformed_cdr PRIVATE ${interface_targets} rtgnav_core::rtgnav_core GTest::gtest_main)
gtest_discover_tests(test_malformed_cdr DISCOVERY_MODE PRE_TEST)

# The generic codec reads the installed .msg files: every interface package's prefix.
set(interface_prefixes)
foreach(pkg IN LISTS interface_packages)
  get_filename_component(prefix "${${pkg}_DIR}/../../.." ABSOLUTE)
  list(APPEND interface_prefixes "${prefix}")
endforeach()
list(JOIN interface_prefixes ":" interface_path)
add_executable(test_message_yaml_all_types
  interfaces/test_message_yaml_all_types.cpp "${CMAKE_CURRENT_BINARY_DIR}/all_interface_types.cpp")
target_include_directories(test_message_yaml_all_types PRIVATE interfaces)
target_link_libraries(test_message_yaml_all_types PRIVATE ${interface_targets} rtgnav_core::rtgnav_core GTest::gtest_main)
gtest_discover_tests(test_message_yaml_all_types DISCOVERY_MODE PRE_TEST
  PROPERTIES ENVIRONMENT "RTGNAV_INTERFACE_PATH=${interface_path}")

# rtgnav topic / node against other processes: the talker and listener of rtgnav_core,
# a bare Fast DDS participant, a composed mission (loopback only, a domain per test run).
find_package(rtgnav_testing REQUIRED)
find_program(RTGNAV_EXE rtgnav REQUIRED)
get_filename_component(rtgnav_core_prefix "${rtgnav_core_DIR}/../../.." ABSOLUTE)
add_executable(test_graph_tools tools/test_graph_tools.cpp)
target_link_libraries(test_graph_tools PRIVATE rtgnav_core::rtgnav_core rtgnav_testing::rtgnav_testing
  std_msgs::std_msgs GTest::gtest_main)
target_compile_definitions(test_graph_tools PRIVATE
  RTGNAV_EXE="${RTGNAV_EXE}"
  RTGNAV_TALKER_EXE="${rtgnav_core_prefix}/lib/rtgnav_core/talker"
  RTGNAV_LISTENER_EXE="${rtgnav_core_prefix}/lib/rtgnav_core/listener"
  RTGNAV_SCENARIO_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../config/scenarios"
  RTGNAV_LAUNCH_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../launch_scripts")
gtest_discover_tests(test_graph_tools DISCOVERY_MODE PRE_TEST
  PROPERTIES ENVIRONMENT "RTGNAV_INTERFACE_PATH=${interface_path};ROS_LOCALHOST_ONLY=1" TIMEOUT 120)

# rtgnav launch running processes: labels, Ctrl-C order, respawn, on_exit: shutdown, errors.
add_executable(test_launch launch/test_launch.cpp)
target_link_libraries(test_launch PRIVATE rtgnav_testing::rtgnav_testing GTest::gtest_main)
target_compile_definitions(test_launch PRIVATE RTGNAV_EXE="${RTGNAV_EXE}")
gtest_discover_tests(test_launch DISCOVERY_MODE PRE_TEST PROPERTIES ENVIRONMENT "ROS_LOCALHOST_ONLY=1" TIMEOUT 120)

# The mission launch files composed and split, each evaluated by `rtgnav evaluate` (real time).
add_executable(test_mission_launch launch/test_mission_launch.cpp)
target_link_libraries(test_mission_launch PRIVATE rtgnav_testing::rtgnav_testing rtgnav_core::rtgnav_core GTest::gtest_main)
target_compile_definitions(test_mission_launch PRIVATE RTGNAV_EXE="${RTGNAV_EXE}"
  RTGNAV_CONFIG_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../config"
  RTGNAV_LAUNCH_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../launch_scripts"
  RTGNAV_SCENARIO_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../config/scenarios")
gtest_discover_tests(test_mission_launch DISCOVERY_MODE PRE_TEST PROPERTIES ENVIRONMENT "ROS_LOCALHOST_ONLY=1" TIMEOUT 600)

# Component faults in a launched split mission: a process killed, respawned.
add_executable(test_faults launch/test_faults.cpp)
target_link_libraries(test_faults PRIVATE rtgnav_testing::rtgnav_testing rtgnav_core::rtgnav_core nav_msgs::nav_msgs
  geometry_msgs::geometry_msgs rtgnav_msgs::rtgnav_msgs
  GTest::gtest_main)
target_compile_definitions(test_faults PRIVATE RTGNAV_EXE="${RTGNAV_EXE}"
  RTGNAV_LAUNCH_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../launch_scripts"
  RTGNAV_SCENARIO_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../config/scenarios")
gtest_discover_tests(test_faults DISCOVERY_MODE PRE_TEST PROPERTIES ENVIRONMENT "ROS_LOCALHOST_ONLY=1" TIMEOUT 400)

# Two hosts in two network namespaces (root only; skipped otherwise), the link cut mid-run.
add_executable(test_two_hosts launch/test_two_hosts.cpp)
target_link_libraries(test_two_hosts PRIVATE rtgnav_testing::rtgnav_testing rtgnav_core::rtgnav_core GTest::gtest_main)
target_compile_definitions(test_two_hosts PRIVATE RTGNAV_EXE="${RTGNAV_EXE}"
  RTGNAV_LAUNCH_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../launch_scripts"
  RTGNAV_SCENARIO_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../config/scenarios"
  RTGNAV_CONFIG_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../config")
gtest_discover_tests(test_two_hosts DISCOVERY_MODE PRE_TEST TIMEOUT 400)

# rtgnav against a second DDS implementation (Eclipse Cyclone DDS).
# DDS Security between processes (the capture part needs root for its network namespace).
add_executable(test_security security/test_security.cpp)
target_link_libraries(test_security PRIVATE rtgnav_testing::rtgnav_testing GTest::gtest_main)
target_compile_definitions(test_security PRIVATE RTGNAV_EXE="${RTGNAV_EXE}"
  RTGNAV_TALKER_EXE="${rtgnav_core_prefix}/lib/rtgnav_core/talker"
  RTGNAV_LISTENER_EXE="${rtgnav_core_prefix}/lib/rtgnav_core/listener"
  RTGNAV_LAUNCH_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../launch_scripts"
  RTGNAV_CONFIG_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../config"
  RTGNAV_SECURITY_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}/security")
gtest_discover_tests(test_security DISCOVERY_MODE PRE_TEST PROPERTIES ENVIRONMENT "ROS_LOCALHOST_ONLY=1" TIMEOUT 300)

add_subdirectory(interop)
