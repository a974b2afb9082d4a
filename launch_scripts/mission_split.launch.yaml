# The mission's component graph split over five processes — simulator, perception, power
# budget (the rover's side), planner and controller (the ground's) — talking over DDS, on
# simulated time from the simulator's /clock:
#   rtgnav launch launch_scripts/mission_split.launch.yaml [scenario:=FILE] [planner:=energy] [real_time_factor:=1.0]
#   rtgnav evaluate config/scenarios/mission_small.yaml     # sends the goal, prints the metrics
launch:
- arg: {name: scenario, default: "$(dirname)/../config/scenarios/mission_small.yaml",
        description: "the scenario file: terrain, rover, power, start; every component reads it"}
- arg: {name: planner, default: energy, description: "energy | baseline | speedcap"}
- arg: {name: tracking, default: power_aware, description: "the NMPC's mode: power_aware | paper"}
- arg: {name: real_time_factor, default: "1.0", description: "simulated seconds per wall second"}
- arg: {name: map_size, default: "[30.0, 16.0]", description: "perception's map extent [x, y] in m: the scenario's terrain.size_m"}
- let: {name: config, value: "$(dirname)/../config"}
- include: {file: mission_rover_side.launch.yaml}
- include: {file: mission_ground_side.launch.yaml}
