# A 2D grid map: each cell the probability of occupancy in [0, 100], -1 unknown.
std_msgs/Header header
MapMetaData info
int8[] data                    # row-major, starting at (0,0)
