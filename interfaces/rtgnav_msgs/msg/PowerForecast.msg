# Available power over the coming horizon, from power_budget's source model (RTG decay,
# sun geometry with the panels at the rover's current attitude), for the planner.
std_msgs/Header header
builtin_interfaces/Time start_time   # time of available_w[0]
float64 period_s                # spacing of the samples [s]
float64[] available_w           # P_avail [W]
float64[] limit_w               # P_avail + battery discharge allowance (as of now) [W]
