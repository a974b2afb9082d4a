# The mission's component graph split over five processes — simulator, perception, power
# budget (the rover's side), planner and controller (the ground's) — talking over DDS, on
# simulated time from the simulator's /clock. The arguments are the side files' (given on
# the command line, they reach both):
#   rtgnav launch launch_scripts/mission_split.launch.yaml [scenario:=FILE] [planner:=energy] [real_time_factor:=1.0]
#   rtgnav evaluate config/scenarios/mission_small.yaml     # sends the goal, prints the metrics
launch:
- include: {file: mission_rover_side.launch.yaml}
- include: {file: mission_ground_side.launch.yaml}
