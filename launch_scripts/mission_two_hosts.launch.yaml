# One side of the mission graph per machine: side:=rover (simulator, perception, power
# budget) on one host, side:=ground (planner, controller) on the other, over DDS with the
# multi-host profile (unicast to the peer; set its address in the profile first):
#   FASTRTPS_DEFAULT_PROFILES_FILE=config/dds/multi_host.xml \
#     rtgnav launch launch_scripts/mission_two_hosts.launch.yaml side:=rover
#   FASTRTPS_DEFAULT_PROFILES_FILE=config/dds/multi_host.xml \
#     rtgnav launch launch_scripts/mission_two_hosts.launch.yaml side:=ground
launch:
- arg: {name: side, description: "rover | ground"}
- arg: {name: scenario, default: "$(dirname)/../config/scenarios/mission_small.yaml",
        description: "the scenario file: terrain, rover, power, start; every component reads it"}
- arg: {name: planner, default: energy, description: "energy | baseline | speedcap"}
- arg: {name: tracking, default: power_aware, description: "the NMPC's mode: power_aware | paper"}
- arg: {name: real_time_factor, default: "1.0", description: "simulated seconds per wall second"}
- arg: {name: map_size, default: "[30.0, 16.0]", description: "perception's map extent [x, y] in m: the scenario's terrain.size_m"}
- let: {name: config, value: "$(dirname)/../config"}
- include: {file: "mission_$(var side)_side.launch.yaml"}
