rtgnav_compile_tests_at_o1()
find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(test_power_model
  test_motion_power.cpp test_smooth_penalty.cpp test_battery_and_sources.cpp test_power_config.cpp
  test_power_profile.cpp test_power_budget.cpp test_power_books.cpp)
target_link_libraries(test_power_model PRIVATE rtgnav_power GTest::gtest_main)
target_compile_definitions(test_power_model PRIVATE RTGNAV_CONFIG_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../../config")
gtest_discover_tests(test_power_model DISCOVERY_MODE PRE_TEST)

find_package(rtgnav_testing REQUIRED)
add_executable(test_power_budget_component test_power_budget_component.cpp)
target_link_libraries(test_power_budget_component PRIVATE rtgnav_power rtgnav_testing::rtgnav_testing rtgnav_msgs::rtgnav_msgs
  GTest::gtest_main)
set_target_properties(test_power_budget_component PROPERTIES CXX_STANDARD 20)
target_compile_options(test_power_budget_component PRIVATE -Wno-missing-field-initializers)
add_dependencies(test_power_budget_component rtgnav_power_components)
gtest_discover_tests(test_power_budget_component DISCOVERY_MODE PRE_TEST
  PROPERTIES ENVIRONMENT "RTGNAV_COMPONENT_PATH=${CMAKE_BINARY_DIR}/rtgnav_component_prefix;ROS_LOCALHOST_ONLY=1")
