# One side of the mission graph per machine: side:=rover (simulator, perception, power
# budget) on one host, side:=ground (planner, controller) on the other, over DDS with the
# multi-host profile (unicast to the peer; set its address in the profile first). The other
# arguments are the side files':
#   FASTRTPS_DEFAULT_PROFILES_FILE=config/dds/multi_host.xml \
#     rtgnav launch launch_scripts/mission_two_hosts.launch.yaml side:=rover
#   FASTRTPS_DEFAULT_PROFILES_FILE=config/dds/multi_host.xml \
#     rtgnav launch launch_scripts/mission_two_hosts.launch.yaml side:=ground
launch:
- arg: {name: side, description: "rover | ground"}
- include: {file: "mission_$(var side)_side.launch.yaml"}
