# libFuzzer targets (issue 12): every interface package's types as rtgnav registers them,
# and the YAML readers (parameter files, launch files, scenarios, power_budget's books). Not a colcon package:
# launch_scripts/fuzz.sh configures this with clang++ against the normal install (sourced)
# and runs the targets. The code under test is compiled here, instrumented for coverage,
# AddressSanitizer and UBSan: the generated type sources (installed by each interface
# package under share/<pkg>/cpp) and the reader sources from src/. What they call in
# rtgnav's and Debian's libraries runs uninstrumented.
cmake_minimum_required(VERSION 3.16)
project(rtgnav_fuzz CXX)

if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "tests/fuzz needs clang++ (libFuzzer): run launch_scripts/fuzz.sh")
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(sanitizers -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
# Eigen under ASan would switch to its own aligned malloc (see launch_scripts/build.sh).
add_compile_options(-g -O1 ${sanitizers} -fsanitize=fuzzer-no-link -DEIGEN_MALLOC_ALREADY_ALIGNED=1)
add_link_options(${sanitizers})

set(rtgnav_src "${CMAKE_CURRENT_SOURCE_DIR}/../../src")
find_package(fastcdr REQUIRED)
find_package(fastrtps REQUIRED)
find_package(rtgnav_core REQUIRED)
get_target_property(rtgnav_core_includes rtgnav_core::rtgnav_core INTERFACE_INCLUDE_DIRECTORIES)

# One static library of instrumented types per interface package, from its installed sources.
include("${CMAKE_CURRENT_SOURCE_DIR}/../interface_packages.cmake")
foreach(pkg IN LISTS interface_packages)
  find_package(${pkg} REQUIRED)
  get_filename_component(prefix "${${pkg}_DIR}/../../.." ABSOLUTE)
  set(sources)
  set(type_includes "")
  set(type_entries "")
  foreach(msg IN LISTS ${pkg}_MESSAGES)
    list(APPEND sources "${prefix}/share/${pkg}/cpp/${pkg}/msg/${msg}.cxx"
                        "${prefix}/share/${pkg}/cpp/${pkg}/msg/${msg}PubSubTypes.cxx")
    string(APPEND type_includes "#include \"${pkg}/msg/${msg}PubSubTypes.h\"\n")
    string(APPEND type_entries "      {\"${pkg}/${msg}\", [] { return std::unique_ptr<TopicDataType>("
                               "new rtgnav::RefusingMalformed<${pkg}::msg::${msg}PubSubType>()); }},\n")
  endforeach()
  add_library(fuzz_types_${pkg} STATIC ${sources})
  # The generated sources include their own headers by bare name ("Gid.h").
  target_include_directories(fuzz_types_${pkg} PUBLIC "${prefix}/include" PRIVATE "${prefix}/include/${pkg}/msg")
  target_link_libraries(fuzz_types_${pkg} PUBLIC fastcdr fastrtps)
  foreach(dep IN LISTS ${pkg}_DEPENDENCIES)
    target_link_libraries(fuzz_types_${pkg} PUBLIC fuzz_types_${dep})
  endforeach()

  configure_file(package_types.cpp.in "${CMAKE_CURRENT_BINARY_DIR}/${pkg}_types.cpp" @ONLY)
  add_library(fuzz_table_${pkg} STATIC "${CMAKE_CURRENT_BINARY_DIR}/${pkg}_types.cpp")
  target_include_directories(fuzz_table_${pkg} PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}" ${rtgnav_core_includes})
  target_link_libraries(fuzz_table_${pkg} PUBLIC fuzz_types_${pkg})
  add_executable(fuzz_${pkg}_cdr cdr_fuzz_target.cpp)
  target_link_libraries(fuzz_${pkg}_cdr PRIVATE fuzz_table_${pkg})
  target_link_options(fuzz_${pkg}_cdr PRIVATE -fsanitize=fuzzer)
  add_executable(seed_${pkg}_cdr cdr_seed_corpus.cpp)
  target_link_libraries(seed_${pkg}_cdr PRIVATE fuzz_table_${pkg})
endforeach()

# The YAML readers: their sources compiled here, the rest of rtgnav linked as installed.
find_package(yaml-cpp REQUIRED)
find_package(rtgnav_terrain REQUIRED)
find_package(rtgnav_power REQUIRED)
add_executable(fuzz_parameter_file parameter_file_fuzz_target.cpp "${rtgnav_src}/rtgnav_core/src/parameter_file.cpp")
target_link_libraries(fuzz_parameter_file PRIVATE rtgnav_core::rtgnav_core yaml-cpp)
add_executable(fuzz_launch_file launch_file_fuzz_target.cpp "${rtgnav_src}/rtgnav_tools/src/launch_file.cpp")
target_include_directories(fuzz_launch_file PRIVATE "${rtgnav_src}/rtgnav_tools/src")
target_compile_definitions(fuzz_launch_file PRIVATE RTGNAV_LAUNCH_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../launch_scripts")
target_link_libraries(fuzz_launch_file PRIVATE rtgnav_core::rtgnav_core yaml-cpp)
add_executable(fuzz_scenario scenario_fuzz_target.cpp "${rtgnav_src}/rtgnav_tools/src/scenario_world.cpp"
  "${rtgnav_src}/rtgnav_power/src/power_config.cpp")
target_include_directories(fuzz_scenario PRIVATE "${rtgnav_src}/rtgnav_tools/src" ${rtgnav_core_includes})
target_link_libraries(fuzz_scenario PRIVATE rtgnav_terrain::rtgnav_terrain rtgnav_power::rtgnav_power yaml-cpp)
add_executable(fuzz_power_books power_books_fuzz_target.cpp "${rtgnav_src}/rtgnav_power/src/power_books.cpp")
target_include_directories(fuzz_power_books PRIVATE ${rtgnav_core_includes})
target_link_libraries(fuzz_power_books PRIVATE rtgnav_power::rtgnav_power yaml-cpp)
foreach(target fuzz_parameter_file fuzz_launch_file fuzz_scenario fuzz_power_books)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
