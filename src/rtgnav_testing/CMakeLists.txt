cmake_minimum_required(VERSION 3.16)
project(rtgnav_testing CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra)

find_package(rtgnav_core REQUIRED)
find_package(GTest REQUIRED)

add_library(rtgnav_testing SHARED src/component_fixture.cpp)
add_library(rtgnav_testing::rtgnav_testing ALIAS rtgnav_testing)
target_include_directories(rtgnav_testing PUBLIC
  "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>" "$<INSTALL_INTERFACE:include>")
target_link_libraries(rtgnav_testing PUBLIC rtgnav_core::rtgnav_core GTest::gtest)

find_package(rtgnav_cmake REQUIRED)
rtgnav_install_library(TARGETS rtgnav_testing DEPENDENCIES rtgnav_core GTest)

include(CTest)
if(BUILD_TESTING)
  rtgnav_compile_tests_at_o1()
  find_package(std_msgs REQUIRED)
  include(GoogleTest)
  add_executable(test_component_fixture test/test_component_fixture.cpp)
  target_link_libraries(test_component_fixture PRIVATE rtgnav_testing std_msgs::std_msgs GTest::gtest_main)
  # Designated initializers leave the other options at their defaults, on purpose;
  # -Wrestrict: a GCC 12 false positive inside std::string.
  target_compile_options(test_component_fixture PRIVATE -Wno-missing-field-initializers -Wno-restrict)
  # C++20 for designated initializers: {.parameters = {...}, .use_dds = true}
  set_target_properties(test_component_fixture PROPERTIES CXX_STANDARD 20)
  gtest_discover_tests(test_component_fixture DISCOVERY_MODE PRE_TEST
    PROPERTIES ENVIRONMENT "ROS_LOCALHOST_ONLY=1" TIMEOUT 60)
endif()
