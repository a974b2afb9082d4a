cmake_minimum_required(VERSION 3.16)
project(rtgnav_interface_generator NONE)

install(FILES
    cmake/rtgnav_interface_generatorConfig.cmake
    cmake/rtgnav_generate_interfaces.cmake
    cmake/interface_package_config.cmake.in
  DESTINATION share/${PROJECT_NAME}/cmake)
install(PROGRAMS scripts/generate_interfaces.py DESTINATION share/${PROJECT_NAME}/scripts)
install(FILES package.xml DESTINATION share/${PROJECT_NAME})

include(CTest)
if(BUILD_TESTING)
  include(cmake/rtgnav_interface_generatorConfig.cmake)
  foreach(test_case GeneratorScriptTest CMakeBuildTest)
    add_test(NAME generator.${test_case}
      COMMAND "${RTGNAV_PYTHON_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/test/test_generator.py"
              ${test_case})
    set_tests_properties(generator.${test_case} PROPERTIES
      ENVIRONMENT "RTGNAV_FASTDDSGEN=${RTGNAV_FASTDDSGEN};RTGNAV_TEST_CMAKE=${CMAKE_COMMAND}"
      TIMEOUT 300)
  endforeach()
endif()
