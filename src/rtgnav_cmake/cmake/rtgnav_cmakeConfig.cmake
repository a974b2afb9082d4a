# rtgnav_cmake: CMake helpers shared by the workspace's library packages.
include("${CMAKE_CURRENT_LIST_DIR}/rtgnav_install_library.cmake")
