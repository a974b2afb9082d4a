cmake_minimum_required(VERSION 3.16)
project(rtgnav_cmake NONE)
install(FILES cmake/rtgnav_cmakeConfig.cmake cmake/rtgnav_install_library.cmake
  cmake/rtgnav_test_options.cmake DESTINATION share/${PROJECT_NAME}/cmake)
install(FILES package.xml DESTINATION share/${PROJECT_NAME})
