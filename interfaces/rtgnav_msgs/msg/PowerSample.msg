# One reading of the rover's electrical power, from the power sensor (the simulator's
# or a real one) to power_budget. Positive power is drawn from the bus.
std_msgs/Header header

float64 consumed_w          # P_cons = P_base + P_mot, what the bus delivered [W]
float64 base_w              # P_base: perception, planning, control, misc [W]
float64 motion_w            # P_mot = P_lin + P_rot + P_res after the regeneration policy [W]
float64 linear_w            # P_lin = m (a_B + g sin(phi)) v_B [W]
float64 rotational_w        # P_rot = I_z omegadot_B omega_B [W]
float64 resistance_w        # P_res = (C0 + C1 |v_B| + C2 v_B^2) v_B [W]
float64 available_w         # P_avail = P_RTG + P_solar at this instant [W]
float64 rtg_w               # P_RTG [W]
float64 solar_w             # P_solar [W]
