# A 2.5D terrain map built by perception for the planner: a regular grid (geometry as
# nav_msgs/MapMetaData: cell (0,0) at info.origin, rows along y, columns along x) and
# any number of named layers over it. Conventional layers and units:
#   elevation [m], slope [rad], roughness [m], step [m],
#   traversability [0 impassable .. 1 free], observed [0 prior only .. 1 seen by the sensor]
std_msgs/Header header          # frame_id: the map frame
nav_msgs/MapMetaData info
TerrainLayer[] layers
uint32 map_version              # increases whenever the layers change
float32 observed_fraction       # share of cells seen by the sensor [0, 1]
