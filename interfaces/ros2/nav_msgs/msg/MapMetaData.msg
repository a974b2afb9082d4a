# Geometry of an occupancy grid.
builtin_interfaces/Time map_load_time
float32 resolution             # [m/cell]
uint32 width                   # [cells]
uint32 height                  # [cells]
geometry_msgs/Pose origin      # pose of cell (0,0) in the map frame
