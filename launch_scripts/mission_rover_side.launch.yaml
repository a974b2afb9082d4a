# The rover's side of the mission graph, each component a process of its own: the
# simulator (the rover itself, with /clock), perception and the power budget. Included by
# mission_split.launch.yaml and mission_two_hosts.launch.yaml (side:=rover); on its own:
#   rtgnav launch launch_scripts/mission_rover_side.launch.yaml [scenario:=FILE]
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
- arg: {name: power_books, default: "",
        description: "a file for power_budget's books: a respawned power_budget goes on from them (empty: it starts from soc0)"}
- arg: {name: respawn_delay, default: "1.0", description: "seconds before a component that died is started again"}
- let: {name: config, value: "$(dirname)/../config"}
- set_env: {name: ROS_SECURITY_ENABLE, value: $(var secure)}
- set_env: {name: ROS_SECURITY_STRATEGY, value: Enforce}
- set_env: {name: ROS_SECURITY_KEYSTORE, value: $(var keystore)}
# Every process over UDP only: a component killed while it held a shared-memory port's
# mutex (Fast DDS 2.9's are not robust) left the simulator's publishing thread waiting 1 s
# a send (README, "Faults").
- set_env: {name: RTGNAV_SHARED_MEMORY, value: "0"}
- node:
    pkg: rtgnav_sim
    exec: terrain_sim
    name: terrain_sim
    ros_args: "--enclave /rtgnav/terrain_sim"
    # Idle OpenMP workers sleep instead of spinning: a spinning one takes the CPU the
    # other processes (the 20 Hz controller) need.
    env: [{name: OMP_WAIT_POLICY, value: passive}]
    on_exit: shutdown
    param:
    - {name: scenario_file, value: $(var scenario)}
    - {name: sim.publish_clock, value: true}
    - {name: sim.real_time_factor, value: $(var real_time_factor)}
    - {name: sim.publish_prior_map, value: true}
    - {name: use_sim_time, value: true}
- node:
    pkg: rtgnav_perception
    exec: terrain_perception
    name: terrain_perception
    ros_args: "--enclave /rtgnav/terrain_perception"
    # Below the simulator and the controller: a plan or a scan may wait, a control step not.
    launch-prefix: nice -n 10
    respawn: true
    respawn_delay: $(var respawn_delay)
    param:
    - {from: $(var config)/perception.yaml}
    - {name: map.size_m, value: $(var map_size)}
    - {name: prior.topic, value: /terrain/prior}
    - {name: use_sim_time, value: true}
- node:
    pkg: rtgnav_power
    exec: power_budget
    name: power_budget
    ros_args: "--enclave /rtgnav/power_budget"
    respawn: true
    respawn_delay: $(var respawn_delay)
    param:
    - {from: $(var config)/power_budget.yaml}
    - {name: power_config_file, value: $(var scenario)}
    - {name: books_file, value: $(var power_books)}
    - {name: use_sim_time, value: true}
