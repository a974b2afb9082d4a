# The NMPC tracker's word on each control step: what it commanded, why, and how well the
# rover follows the trajectory.
uint8 MODE_PAPER = 0            # the paper's NMPC (no power term)
uint8 MODE_POWER_AWARE = 1      # with P_cons <= cap over the horizon

uint8 SOURCE_IDLE = 0           # no trajectory: holding still
uint8 SOURCE_SOLVED = 1         # this step's solve
uint8 SOURCE_FALLBACK = 2       # the last good solution's input (the solve failed or was late)
uint8 SOURCE_SAFE_STOP = 3      # stopping: repeated failures, bad odometry or a bad trajectory
uint8 SOURCE_ARRIVED = 4        # at the trajectory's goal
uint8 SOURCE_TURNING_TO_GOAL = 5  # past the trajectory's end with its goal behind: turning in place to face it

std_msgs/Header header
uint32 trajectory_id            # the trajectory tracked (0: none)
uint8 mode                      # one of MODE_*
uint8 source                    # one of SOURCE_*
string warning                  # why the step did not solve normally; empty otherwise

float64 cross_track_error_m     # lateral offset from the reference pose now [m]
float64 speed_error_m_s         # commanded - reference projected speed [m/s]
float64 solve_time_s            # wall time of this step's solve [s]
int32 iterations                # Ipopt iterations
int32 solver_status             # Ipopt::ApplicationReturnStatus
float64 commanded_speed_m_s     # body speed sent on /cmd_vel [m/s]
float64 commanded_yaw_rate_rad_s  # body yaw rate sent on /cmd_vel [rad/s]
float64 power_bias_w            # measured - model power the power-aware mode corrects by [W]
float64 power_limit_w           # the cap the power-aware mode holds the horizon to now [W]
bool nominal_power_fallback     # no /power/status for power_status_timeout_s: the configured nominal cap
