# The ground's side of the mission graph, each component a process of its own: the
# planner and the NMPC controller. Included by mission_split.launch.yaml and
# mission_two_hosts.launch.yaml (side:=ground); on its own:
#   rtgnav launch launch_scripts/mission_ground_side.launch.yaml [scenario:=FILE] [planner:=energy]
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
- arg: {name: respawn_delay, default: "1.0", description: "seconds before a component that died is started again"}
- let: {name: config, value: "$(dirname)/../config"}
- set_env: {name: ROS_SECURITY_ENABLE, value: $(var secure)}
- set_env: {name: ROS_SECURITY_STRATEGY, value: Enforce}
- set_env: {name: ROS_SECURITY_KEYSTORE, value: $(var keystore)}
# Every process over UDP only, as on the rover's side (its file says why).
- set_env: {name: RTGNAV_SHARED_MEMORY, value: "0"}
- node:
    pkg: rtgnav_planner
    exec: planner
    name: planner
    ros_args: "--enclave /rtgnav/planner"
    # Below the simulator and the controller: a plan or a scan may wait, a control step not.
    launch-prefix: nice -n 10
    # Idle OpenMP workers sleep instead of spinning: a spinning one takes the CPU the
    # other processes (the 20 Hz controller) need.
    env: [{name: OMP_WAIT_POLICY, value: passive}]
    respawn: true
    respawn_delay: $(var respawn_delay)
    param:
    - {from: $(var config)/planner.yaml}
    - {from: $(var config)/planner_real_time.yaml}
    - {name: power_config_file, value: $(var scenario)}
    - {name: mode, value: $(var planner)}
    - {name: use_sim_time, value: true}
- node:
    pkg: rtgnav_nmpc
    exec: nmpc_tracker
    name: nmpc_tracker
    ros_args: "--enclave /rtgnav/nmpc_tracker"
    respawn: true
    respawn_delay: $(var respawn_delay)
    param:
    - {from: $(var config)/nmpc.yaml}
    - {from: $(var config)/nmpc_real_time.yaml}
    - {name: power_config_file, value: $(var scenario)}
    - {name: mode, value: $(var tracking)}
    - {name: use_sim_time, value: true}
