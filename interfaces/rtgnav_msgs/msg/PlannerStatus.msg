# The planner's word on its last request: a plan, or why there is none (the controller
# never gets an empty or stale trajectory instead).
uint8 STATE_IDLE = 0            # no goal yet
uint8 STATE_PLANNED = 1         # a trajectory was published (trajectory_id)
uint8 STATE_FAILED = 2          # no plan: see reason
uint8 STATE_WAITING = 3         # a goal, but no map or odometry yet

std_msgs/Header header
uint8 state                     # one of STATE_*
string reason                   # why it failed or waits
uint32 trajectory_id            # the last published trajectory
string planner_mode             # energy | baseline | speedcap
float64 planning_time_s         # [s]
float64 planned_peak_power_w    # dense peak of P_cons [W]
float64 power_limit_w           # [W]
float64 duration_s              # [s]
float64 lower_bound_s           # T_lb, the power-limited minimum time along the path [s]
