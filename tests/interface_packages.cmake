# Every interface package rtgnav builds, in dependency order: the type tests here and the
# fuzz targets (tests/fuzz, its own CMake project) cover each of them.
set(interface_packages
  builtin_interfaces std_msgs geometry_msgs sensor_msgs nav_msgs rosgraph_msgs rmw_dds_common
  rtgnav_msgs)
