cmake_minimum_required(VERSION 3.16)
project(rtgnav_core CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra)

find_package(rtgnav_cmake REQUIRED)
find_package(fastcdr REQUIRED)
find_package(fastrtps REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(builtin_interfaces REQUIRED)
find_package(rosgraph_msgs REQUIRED)
find_package(rmw_dds_common REQUIRED)
find_package(std_msgs REQUIRED)
find_package(Threads REQUIRED)
find_package(OpenSSL REQUIRED)

add_library(rtgnav_core SHARED
  src/clock.cpp
  src/component.cpp
  src/context.cpp
  src/dead_shared_memory.cpp
  src/fresh_participant_id.cpp
  src/executor.cpp
  src/graph.cpp
  src/heap_policy.cpp
  src/humble_discovery_info_type.cpp
  src/install_prefixes.cpp
  src/intra_process.cpp
  src/logger.cpp
  src/mapped_files.cpp
  src/message_definition.cpp
  src/message_yaml.cpp
  src/names.cpp
  src/node.cpp
  src/node_parameters.cpp
  src/parameter.cpp
  src/parameter_file.cpp
  src/publisher.cpp
  src/qos.cpp
  src/ros_args.cpp
  src/security.cpp
  src/serialized_message.cpp
  src/signal_handling.cpp
  src/subscription.cpp
  src/time_source.cpp
  src/timer.cpp)
add_library(rtgnav_core::rtgnav_core ALIAS rtgnav_core)
target_include_directories(rtgnav_core PUBLIC
  "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>" "$<INSTALL_INTERFACE:include>")
target_link_libraries(rtgnav_core
  PUBLIC fastrtps fastcdr builtin_interfaces::builtin_interfaces rosgraph_msgs::rosgraph_msgs
         rmw_dds_common::rmw_dds_common Threads::Threads yaml-cpp OpenSSL::Crypto
  PRIVATE ${CMAKE_DL_LIBS})

include(cmake/rtgnav_components.cmake)

add_executable(component_container src/component_container.cpp)
target_link_libraries(component_container PRIVATE rtgnav_core yaml-cpp)

# Demo components: Talker and Listener on `chatter`, as ROS 2's demo_nodes_cpp.
add_library(rtgnav_demo_components SHARED demo/talker.cpp demo/listener.cpp)
target_link_libraries(rtgnav_demo_components PUBLIC rtgnav_core std_msgs::std_msgs)
rtgnav_register_components(TARGET rtgnav_demo_components
                           CLASSES rtgnav_demo::Talker rtgnav_demo::Listener)
rtgnav_add_component_executable(talker CLASS rtgnav_demo::Talker TARGET rtgnav_demo_components)
rtgnav_add_component_executable(listener CLASS rtgnav_demo::Listener TARGET rtgnav_demo_components)

include(GNUInstallDirs)
install(DIRECTORY include/ DESTINATION include)
install(TARGETS rtgnav_core rtgnav_demo_components EXPORT rtgnav_coreTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS component_container DESTINATION lib/${PROJECT_NAME})
install(EXPORT rtgnav_coreTargets NAMESPACE rtgnav_core:: DESTINATION share/${PROJECT_NAME}/cmake)
configure_file(cmake/rtgnav_coreConfig.cmake.in "${CMAKE_CURRENT_BINARY_DIR}/rtgnav_coreConfig.cmake" @ONLY)
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/rtgnav_coreConfig.cmake" cmake/rtgnav_components.cmake
        DESTINATION share/${PROJECT_NAME}/cmake)
install(FILES package.xml DESTINATION share/${PROJECT_NAME})

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(test)
endif()

# Benchmarks (not run by the tests): build/rtgnav_core/rtgnav_core_bench
find_package(benchmark QUIET)
find_package(sensor_msgs QUIET)
if(benchmark_FOUND AND sensor_msgs_FOUND)
  add_executable(rtgnav_core_bench bench/rtgnav_core_bench.cpp)
  target_link_libraries(rtgnav_core_bench PRIVATE rtgnav_core sensor_msgs::sensor_msgs benchmark::benchmark)
  install(TARGETS rtgnav_core_bench DESTINATION lib/${PROJECT_NAME})
endif()
