rtgnav_compile_tests_at_o1()
find_package(GTest REQUIRED)
include(GoogleTest)

# Pure units: no DDS.
add_executable(test_core_units test_names.cpp test_ros_args.cpp test_parameters.cpp test_message_yaml.cpp test_yaml_text.cpp test_silence_watch.cpp
  test_callback_list.cpp
  test_security_settings.cpp test_heap_policy.cpp)
target_link_libraries(test_core_units PRIVATE rtgnav_core GTest::gtest_main)
gtest_discover_tests(test_core_units DISCOVERY_MODE PRE_TEST)

# Nodes, parameters, intra-process delivery, executors (intra-process contexts).
add_executable(test_core_nodes test_node.cpp test_discrete_event.cpp)
target_link_libraries(test_core_nodes PRIVATE rtgnav_core std_msgs::std_msgs GTest::gtest_main)
# Components load from the build-tree index by class name, as the container loads them.
gtest_discover_tests(test_core_nodes DISCOVERY_MODE PRE_TEST
  PROPERTIES ENVIRONMENT "RTGNAV_COMPONENT_PATH=${CMAKE_BINARY_DIR}/rtgnav_component_prefix;ROS_LOCALHOST_ONLY=1")
add_dependencies(test_core_nodes rtgnav_demo_components)

# Across processes over DDS (loopback only).
add_executable(flood_publisher flood_publisher.cpp)
target_link_libraries(flood_publisher PRIVATE rtgnav_core std_msgs::std_msgs)
add_executable(test_core_dds test_dds.cpp test_humble_discovery_info.cpp test_fresh_participant_id.cpp
  test_dead_shared_memory.cpp)
# Internal headers under test, and rtgnav_testing's header-only process helpers (that
# package is built after this one).
target_include_directories(test_core_dds PRIVATE ../src ../../rtgnav_testing/include)
target_link_libraries(test_core_dds PRIVATE rtgnav_core std_msgs::std_msgs GTest::gtest_main)
target_compile_definitions(test_core_dds PRIVATE
  RTGNAV_TALKER_EXE="$<TARGET_FILE:talker>" RTGNAV_LISTENER_EXE="$<TARGET_FILE:listener>"
  RTGNAV_CONTAINER_EXE="$<TARGET_FILE:component_container>" RTGNAV_FLOOD_PUBLISHER_EXE="$<TARGET_FILE:flood_publisher>"
  RTGNAV_CONFIG_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../../config")
gtest_discover_tests(test_core_dds DISCOVERY_MODE PRE_TEST
  PROPERTIES ENVIRONMENT "RTGNAV_COMPONENT_PATH=${CMAKE_BINARY_DIR}/rtgnav_component_prefix;ROS_LOCALHOST_ONLY=1"
             TIMEOUT 60)
add_dependencies(test_core_dds talker listener component_container rtgnav_demo_components flood_publisher)
