# The mission's component graph in one process: simulator, perception, planner, NMPC and
# power budget composed in one component_container (intra-process delivery between them),
# on simulated time paced by the simulator's /clock.
#
#   rtgnav launch launch_scripts/mission_composed.launch.yaml [scenario:=FILE] [planner:=energy]
#   rtgnav evaluate config/scenarios/mission_small.yaml     # sends the goal, prints the metrics
#
# Or send a goal yourself:
#   rtgnav topic pub /goal_pose geometry_msgs/msg/PoseStamped '{header: {frame_id: map}, pose: {position: {x: 24.0, y: 8.0}}}' --once
launch:
- arg: {name: scenario, default: "$(dirname)/../config/scenarios/mission_small.yaml",
        description: "the scenario file: terrain, rover, power, start; every component reads it"}
- arg: {name: planner, default: energy, description: "energy | baseline | speedcap"}
- arg: {name: tracking, default: power_aware, description: "the NMPC's mode: power_aware | paper"}
- arg: {name: real_time_factor, default: "1.0", description: "simulated seconds per wall second"}
- arg: {name: map_size, default: "[30.0, 16.0]", description: "perception's map extent [x, y] in m: the scenario's terrain.size_m"}
- arg: {name: secure, default: "false",
        description: "true: DDS Security (Enforce), each process in its enclave of config/security/policy.xml"}
- arg: {name: keystore, default: "$(dirname)/../keystore",
        description: "the SROS2 keystore: rtgnav security generate_artifacts -k DIR -p config/security/policy.xml"}
- let: {name: config, value: "$(dirname)/../config"}
- set_env: {name: ROS_SECURITY_ENABLE, value: $(var secure)}
- set_env: {name: ROS_SECURITY_STRATEGY, value: Enforce}
- set_env: {name: ROS_SECURITY_KEYSTORE, value: $(var keystore)}
- node_container:
    pkg: rtgnav_core
    exec: component_container
    name: mission
    ros_args: "--enclave /rtgnav/mission"
    # Idle OpenMP workers sleep instead of spinning: a spinning one takes the CPU the
    # other processes (the 20 Hz controller) need.
    env: [{name: OMP_WAIT_POLICY, value: passive}]
    # One thread per node at most: a plan (up to ~0.3 s) must not hold up the 20 Hz
    # controller or the simulator's clock, as it would on a single thread in real time.
    args: "--executor multi --threads 4"
    on_exit: shutdown
    composable_node:
    - pkg: rtgnav_sim
      plugin: rtgnav_sim::TerrainSimComponent
      name: terrain_sim
      param:
      - {name: scenario_file, value: $(var scenario)}
      - {name: sim.publish_clock, value: true}
      - {name: sim.real_time_factor, value: $(var real_time_factor)}
      - {name: sim.publish_prior_map, value: true}
      - {name: use_sim_time, value: true}
    - pkg: rtgnav_perception
      plugin: rtgnav_perception::TerrainPerceptionComponent
      name: terrain_perception
      param:
      - {from: $(var config)/perception.yaml}
      - {name: map.size_m, value: $(var map_size)}
      - {name: prior.topic, value: /terrain/prior}
      - {name: use_sim_time, value: true}
    - pkg: rtgnav_planner
      plugin: rtgnav_planner::PlannerComponent
      name: planner
      param:
      - {from: $(var config)/planner.yaml}
      - {from: $(var config)/planner_real_time.yaml}
      - {name: power_config_file, value: $(var scenario)}
      - {name: mode, value: $(var planner)}
      - {name: use_sim_time, value: true}
    - pkg: rtgnav_nmpc
      plugin: rtgnav_nmpc::NmpcTrackerComponent
      name: nmpc_tracker
      param:
      - {from: $(var config)/nmpc.yaml}
      - {from: $(var config)/nmpc_real_time.yaml}
      - {name: power_config_file, value: $(var scenario)}
      - {name: mode, value: $(var tracking)}
      - {name: use_sim_time, value: true}
    - pkg: rtgnav_power
      plugin: rtgnav_power::PowerBudgetComponent
      name: power_budget
      param:
      - {from: $(var config)/power_budget.yaml}
      - {name: power_config_file, value: $(var scenario)}
      - {name: use_sim_time, value: true}
