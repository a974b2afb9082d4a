cmake_minimum_required(VERSION 3.16)
project(rtgnav_power CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra)

find_package(Eigen3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(rtgnav_core REQUIRED)
find_package(rtgnav_msgs REQUIRED)
find_package(nav_msgs REQUIRED)

# The model: pure C++ (Eigen, yaml-cpp), no DDS.
add_library(rtgnav_power SHARED
  src/battery.cpp
  src/motion_power.cpp
  src/power_books.cpp
  src/power_budget.cpp
  src/power_config.cpp
  src/power_profile.cpp
  src/power_sources.cpp
  src/rover_parameters.cpp
  src/smooth_penalty.cpp)
add_library(rtgnav_power::rtgnav_power ALIAS rtgnav_power)
target_include_directories(rtgnav_power PUBLIC
  "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>" "$<INSTALL_INTERFACE:include>")
target_link_libraries(rtgnav_power PUBLIC Eigen3::Eigen PRIVATE yaml-cpp)
# rtgnav_core/yaml_text.hpp (header-only, yaml-cpp alone): its headers, not its library.
target_include_directories(rtgnav_power PRIVATE "$<TARGET_PROPERTY:rtgnav_core::rtgnav_core,INTERFACE_INCLUDE_DIRECTORIES>")

# The power_budget component.
add_library(rtgnav_power_components SHARED src/power_budget_component.cpp)
target_link_libraries(rtgnav_power_components PUBLIC rtgnav_power rtgnav_core::rtgnav_core
  rtgnav_msgs::rtgnav_msgs nav_msgs::nav_msgs)
rtgnav_register_components(TARGET rtgnav_power_components CLASSES rtgnav_power::PowerBudgetComponent)
rtgnav_add_component_executable(power_budget CLASS rtgnav_power::PowerBudgetComponent
                                TARGET rtgnav_power_components)

find_package(rtgnav_cmake REQUIRED)
rtgnav_install_library(TARGETS rtgnav_power rtgnav_power_components DEPENDENCIES Eigen3 rtgnav_core rtgnav_msgs nav_msgs)

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(test)
endif()
