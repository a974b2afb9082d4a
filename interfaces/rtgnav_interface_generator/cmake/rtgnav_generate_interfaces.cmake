# rtgnav_generate_interfaces(MSGS msg/A.msg ... [DEPENDENCIES pkg ...])
#
# Turns the package's .msg files into one shared library of Fast DDS types:
#   .msg --rosidl_adapter--> .idl --fastddsgen -typeros2 -cs--> C++ (type names pkg::msg::dds_::Name_)
# and installs what downstream packages need:
#   include/<pkg>/msg/*.h(pp)           generated headers; C++ code includes "<pkg>/msg/<name>.hpp"
#                                       (as in ROS 2: "sensor_msgs/msg/point_cloud2.hpp")
#   lib/lib<pkg>__fastdds.so            the types, target <pkg>::<pkg>
#   share/<pkg>/msg/*.msg, idl/<pkg>/msg/*.idl   sources for packages that depend on this one
#   share/<pkg>/cpp/<pkg>/msg/*.cxx     the generated sources (tests/fuzz compiles them instrumented)
#   share/<pkg>/cmake/<pkg>Config.cmake find_package(<pkg>) sets <pkg>_MESSAGES, <pkg>_MSG_DIR,
#                                       <pkg>_IDL_INCLUDE_DIRS
# Generation runs at build time and again only when a .msg, the generator or a
# dependency's IDL changes. A bad .msg fails the build with FILE:LINE: error: ...
function(rtgnav_generate_interfaces)
  cmake_parse_arguments(ARG "" "" "MSGS;DEPENDENCIES" ${ARGN})
  if(ARG_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "rtgnav_generate_interfaces: unknown arguments: ${ARG_UNPARSED_ARGUMENTS}")
  endif()
  if(NOT ARG_MSGS)
    message(FATAL_ERROR "rtgnav_generate_interfaces: no MSGS given for ${PROJECT_NAME}")
  endif()
  set(pkg ${PROJECT_NAME})

  find_package(fastcdr REQUIRED)
  find_package(fastrtps REQUIRED)

  set(gen_dir "${CMAKE_CURRENT_BINARY_DIR}/rtgnav_interfaces")
  set(generator_args --package ${pkg} --output-dir "${gen_dir}" --fastddsgen "${RTGNAV_FASTDDSGEN}")
  set(idl_include_dirs "${gen_dir}/idl")
  set(dependency_targets)
  set(dependency_idl_files)
  foreach(dep IN LISTS ARG_DEPENDENCIES)
    find_package(${dep} REQUIRED)
    list(APPEND generator_args --dependency "${dep}=${${dep}_MSG_DIR}")
    list(APPEND idl_include_dirs ${${dep}_IDL_INCLUDE_DIRS})
    list(APPEND dependency_targets ${dep}::${dep})
    foreach(dep_msg IN LISTS ${dep}_MESSAGES)
      list(APPEND dependency_idl_files "${${dep}_IDL_DIR}/${dep}/msg/${dep_msg}.idl")
    endforeach()
  endforeach()
  list(REMOVE_DUPLICATES idl_include_dirs)
  foreach(include_dir IN LISTS idl_include_dirs)
    if(NOT include_dir STREQUAL "${gen_dir}/idl")
      list(APPEND generator_args --idl-include "${include_dir}")
    endif()
  endforeach()

  # "PointCloud2" -> "point_cloud2.hpp": the generator owns the naming rule (rosidl's).
  set(headers)
  set(msg_args)
  foreach(msg IN LISTS ARG_MSGS)
    get_filename_component(msg_path "${msg}" ABSOLUTE)
    list(APPEND msg_args "${msg_path}")
  endforeach()
  execute_process(
    COMMAND "${RTGNAV_PYTHON_EXECUTABLE}" "${RTGNAV_INTERFACE_GENERATOR_SCRIPT}"
            --package ${pkg} --output-dir "${gen_dir}" --print-header-names ${msg_args}
    OUTPUT_VARIABLE header_names OUTPUT_STRIP_TRAILING_WHITESPACE
    RESULT_VARIABLE header_names_result)
  if(NOT header_names_result EQUAL 0)
    message(FATAL_ERROR "rtgnav_generate_interfaces: could not run ${RTGNAV_INTERFACE_GENERATOR_SCRIPT} with ${RTGNAV_PYTHON_EXECUTABLE} (is python3-rosidl installed?)")
  endif()
  foreach(header_name IN LISTS header_names)
    list(APPEND headers "${gen_dir}/cpp/${pkg}/msg/${header_name}")
  endforeach()

  set(msg_paths)
  set(messages)
  set(idl_files)
  set(sources)
  foreach(msg IN LISTS ARG_MSGS)
    get_filename_component(msg_path "${msg}" ABSOLUTE)
    get_filename_component(name "${msg}" NAME_WE)
    list(APPEND msg_paths "${msg_path}")
    list(APPEND messages ${name})
    list(APPEND idl_files "${gen_dir}/idl/${pkg}/msg/${name}.idl")
    set(cpp "${gen_dir}/cpp/${pkg}/msg/${name}")
    list(APPEND headers "${cpp}.h" "${cpp}PubSubTypes.h")
    list(APPEND sources "${cpp}.cxx" "${cpp}PubSubTypes.cxx")
  endforeach()

  add_custom_command(
    OUTPUT ${idl_files} ${headers} ${sources}
    COMMAND "${RTGNAV_PYTHON_EXECUTABLE}" "${RTGNAV_INTERFACE_GENERATOR_SCRIPT}"
            ${generator_args} ${msg_paths}
    DEPENDS ${msg_paths} "${RTGNAV_INTERFACE_GENERATOR_SCRIPT}" ${dependency_idl_files}
    COMMENT "Generating Fast DDS types for ${pkg}: ${messages}"
    VERBATIM)

  add_library(${pkg} SHARED ${sources} ${headers})
  add_library(${pkg}::${pkg} ALIAS ${pkg})
  # lib<pkg>__fastdds.so: never mistaken for a ROS 2 library of the same package.
  set_target_properties(${pkg} PROPERTIES OUTPUT_NAME ${pkg}__fastdds)
  target_compile_features(${pkg} PUBLIC cxx_std_11)
  target_include_directories(${pkg} PUBLIC
    "$<BUILD_INTERFACE:${gen_dir}/cpp>" "$<INSTALL_INTERFACE:include>")
  target_link_libraries(${pkg} PUBLIC fastcdr fastrtps ${dependency_targets})

  include(GNUInstallDirs)
  install(TARGETS ${pkg} EXPORT ${pkg}Targets
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(FILES ${headers} DESTINATION include/${pkg}/msg)
  # The generated sources too, for builds that compile the types themselves (tests/fuzz:
  # instrumented for libFuzzer).
  install(FILES ${sources} DESTINATION share/${pkg}/cpp/${pkg}/msg)
  install(FILES ${msg_paths} DESTINATION share/${pkg}/msg)
  install(FILES ${idl_files} DESTINATION share/${pkg}/idl/${pkg}/msg)
  install(FILES "${CMAKE_CURRENT_SOURCE_DIR}/package.xml" DESTINATION share/${pkg} OPTIONAL)
  install(EXPORT ${pkg}Targets NAMESPACE ${pkg}:: DESTINATION share/${pkg}/cmake)

  # The same variables the installed Config sets, for use inside this project's build.
  set(${pkg}_MESSAGES ${messages} PARENT_SCOPE)
  set(${pkg}_GENERATED_INCLUDE_DIR "${gen_dir}/cpp" PARENT_SCOPE)

  set(RTGNAV_CONFIG_PACKAGE ${pkg})
  set(RTGNAV_CONFIG_MESSAGES "${messages}")
  set(RTGNAV_CONFIG_DEPENDENCIES "${ARG_DEPENDENCIES}")
  configure_file("${RTGNAV_INTERFACE_GENERATOR_DIR}/cmake/interface_package_config.cmake.in"
                 "${CMAKE_CURRENT_BINARY_DIR}/${pkg}Config.cmake" @ONLY)
  install(FILES "${CMAKE_CURRENT_BINARY_DIR}/${pkg}Config.cmake" DESTINATION share/${pkg}/cmake)
endfunction()
