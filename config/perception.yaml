# terrain_perception parameters (ROS 2 parameter file), for the paper's rover:
#   install/rtgnav_perception/lib/rtgnav_perception/terrain_perception --ros-args --params-file config/perception.yaml
terrain_perception:
  ros__parameters:
    octree_resolution_m: 0.2      # issue target; 0.1 doubles detail at ~3x the insert time (rtgnav bench perception)
    max_insert_range_m: 20.0      # the LiDAR's range
    surface_fusion_scans: 10      # a column's height: the running mean of its scans' highest returns, weight 1/10 from the 10th on (1: the latest alone; README "Perception")
    map:
      origin_m: [0.0, 0.0]
      size_m: [60.0, 60.0]        # the extent kept: bounded memory over a long drive
    filter:
      min_range_m: 0.5
      max_range_m: 20.0
      min_height_m: -5.0          # sensor frame: crater floors below a 1 m mount
      max_height_m: 3.0
      voxel_leaf_m: 0.2           # = octree resolution: one return per voxel (0.1 costs 30 % more insert time)
      outlier_removal: false      # the costly stage; the simulated LiDAR has no spurious returns
    traversability:
      window_radius_m: 0.4        # the plane fit's disc (13 cells at 0.2 m); 0.6 m, half the rover's length, tried: README "Perception"
      tilt_max_deg: 25.0          # rover.limits.tilt_max_deg (static stability of a 2 m track), not a legged robot's 30-40
      step_max_m: 0.25            # rover.limits.step_max_m: about the wheel radius, the highest step it climbs
      roughness_max_m: 0.1        # RMS residual at which roughness alone costs its full weight
    lidar:
      mount_height_m: 1.0         # sim.lidar.mount_height_m: along body z
    pose_history_s: 2.0
    points_queue_depth: 5         # clouds waiting to be inserted (and, apart, for their odometry); past it the oldest are dropped, counted and logged
    publish_rate_hz: 2.0          # /terrain/map and /terrain/traversability
    octree_save_path: ""          # set to write the OctoMap (.bt) on shutdown
