# Progress of a mission, from the mission runner to viewers and reports.
uint8 STATE_IDLE = 0
uint8 STATE_PLANNING = 1
uint8 STATE_DRIVING = 2
uint8 STATE_RECHARGING = 3      # waiting at zero velocity for the battery
uint8 STATE_REACHED = 4         # goal reached within tolerance
uint8 STATE_TIMEOUT = 5         # mission timeout passed
uint8 STATE_STUCK = 6           # no progress for the configured time
uint8 STATE_FAILED = 7          # a component failed; see message

std_msgs/Header header
uint8 state                     # one of STATE_*
string scenario                 # scenario name
string message                  # human-readable detail

float64 elapsed_s               # mission time since the goal was sent [s]
float64 distance_to_goal_m      # straight-line distance from the rover to the goal [m]
float64 distance_travelled_m    # path length driven so far [m]
float64 consumed_w              # P_cons now [W]
float64 available_w             # P_avail now [W]
float64 battery_soc             # [0, 1]
uint32 replan_count             # plans made after the first
