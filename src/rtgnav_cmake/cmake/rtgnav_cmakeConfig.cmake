# rtgnav_cmake: CMake helpers shared by the workspace's packages.
include("${CMAKE_CURRENT_LIST_DIR}/rtgnav_install_library.cmake")
include("${CMAKE_CURRENT_LIST_DIR}/rtgnav_test_options.cmake")
