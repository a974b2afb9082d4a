# A piecewise-quintic SE(2) trajectory in the projected frame P, from the planner to
# the NMPC and power_budget. Piece i runs for piece_durations_s[i]; within it, with
# local time t in [0, T_i], each axis is p(t) = sum_{k=0..5} c_k t^k, coefficients
# lowest order first, six per piece: coefficients_x[6 i + k].
uint8 MODE_ENERGY = 0           # the paper's power-constrained planner
uint8 MODE_BASELINE = 1         # no power term (as Xu et al. 2023)
uint8 MODE_SPEEDCAP = 2         # no power term, speed capped to stay under P_avail on flat ground

std_msgs/Header header          # frame_id: the map frame; stamp: when it was planned
builtin_interfaces/Time start_time   # time at which local time of piece 0 is 0
uint32 trajectory_id            # increases with every new plan
uint8 planner_mode              # one of MODE_*

float64[] piece_durations_s     # T_i > 0 [s]
float64[] coefficients_x        # x(t) [m, m/s, m/s^2, ...]
float64[] coefficients_y        # y(t) [m, ...]
float64[] coefficients_yaw      # psi(t), unwrapped [rad, rad/s, ...]
bool[] piece_is_wait            # zero-velocity waiting (recharging) segments

# The planned power profile: P_cons sampled every power_sample_period_s from start_time,
# terrain angles from the map the planner used.
float64 power_sample_period_s   # [s]
float64[] planned_power_w       # [W]
float64 power_limit_w           # P_avail the plan was made for [W]
float64 planned_peak_power_w    # max of planned_power_w [W]
float64 planned_energy_wh       # integral of P_cons over the trajectory [Wh]
float64 planning_time_s         # wall time the planner took [s]
