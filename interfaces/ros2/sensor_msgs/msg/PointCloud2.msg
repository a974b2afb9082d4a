# A collection of N-dimensional points stored as a binary blob.
std_msgs/Header header

# 2D structure of the cloud; height 1 for an unordered cloud
uint32 height
uint32 width

# the layout of one point in data
PointField[] fields

bool    is_bigendian
uint32  point_step    # bytes per point
uint32  row_step      # bytes per row
uint8[] data          # row_step * height bytes

bool is_dense         # true if there are no invalid points
