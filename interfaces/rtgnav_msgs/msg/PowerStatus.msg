# The power books kept by power_budget, for the planner, the NMPC and viewers.
uint8 STATE_NOMINAL = 0         # within the cap, battery above its reserve
uint8 STATE_OVER_LIMIT = 1      # consumed power above the instantaneous cap
uint8 STATE_LOW_BATTERY = 2     # state of charge at or below the reserve
uint8 STATE_RECHARGING = 3      # waiting at zero velocity to recharge
uint8 STATE_STALE = 4           # no power sample for longer than the timeout

std_msgs/Header header
uint8 state                     # one of STATE_*

float64 available_w             # P_avail = P_RTG + P_solar now [W]
float64 limit_w                 # the cap now: P_avail + the battery's discharge allowance [W]
float64 consumed_w              # latest P_cons [W]
builtin_interfaces/Time consumed_stamp  # when consumed_w was measured (its sample's stamp; zero before the first)
float64 margin_w                # limit_w - consumed_w; negative while over the cap [W]
float64 base_w                  # P_base [W]
float64 motion_budget_w         # what motion may draw now: limit_w - base_w [W]
float64 peak_consumed_w         # highest P_cons since start [W]
float64 planned_consumed_w      # P_cons the current trajectory planned for now; NaN without one [W]
float64 planned_error_w         # consumed_w - planned_consumed_w; NaN without a plan [W]
bool over_limit                 # consumed_w > limit_w now
bool hold_requested             # battery at its reserve: the planner waits at zero velocity to recharge
bool nominal_fallback           # no power sample for sample_timeout_s: the nominal cap is reported

float64 battery_soc             # state of charge [0, 1]
float64 battery_reserve_soc     # the reserve the energy constraint keeps [0, 1]
float64 battery_energy_wh       # energy stored now [Wh]
float64 battery_capacity_wh     # [Wh]

float64 energy_consumed_wh      # integral of P_cons since start [Wh]
float64 energy_available_wh     # integral of P_avail since start [Wh]
float64 time_over_limit_s       # total time with P_cons > P_avail [s]
uint32 violation_count          # number of separate episodes over the cap
