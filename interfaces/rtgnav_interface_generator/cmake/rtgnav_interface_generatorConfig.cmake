# rtgnav_interface_generator: provides rtgnav_generate_interfaces() (see that file).
# Works installed (share/rtgnav_interface_generator/cmake) and from the source tree alike.
get_filename_component(RTGNAV_INTERFACE_GENERATOR_DIR "${CMAKE_CURRENT_LIST_DIR}/.." ABSOLUTE)
set(RTGNAV_INTERFACE_GENERATOR_SCRIPT "${RTGNAV_INTERFACE_GENERATOR_DIR}/scripts/generate_interfaces.py")

# colcon and rosidl_adapter live in Debian's python3; another python3 may come first on PATH.
if(EXISTS /usr/bin/python3)
  set(_rtgnav_default_python /usr/bin/python3)
else()
  find_program(_rtgnav_default_python python3 REQUIRED)
endif()
set(RTGNAV_PYTHON_EXECUTABLE "${_rtgnav_default_python}" CACHE FILEPATH
    "Python 3 with rosidl_adapter (Debian: python3-rosidl)")
find_program(RTGNAV_FASTDDSGEN fastddsgen REQUIRED)

include("${CMAKE_CURRENT_LIST_DIR}/rtgnav_generate_interfaces.cmake")
