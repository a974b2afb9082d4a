# power_budget's books (rtgnav): read back when it starts again
time_s: 12.300000000000001
battery_energy_wh: 449.87654321
battery_wasted_wh: 0
battery_unmet_wh: 0
last_consumed_w: 187.25
last_available_w: 200
peak_consumed_w: 203.5
energy_consumed_wh: 0.61234
energy_available_wh: 0.68333
time_over_limit_s: 0.25
violation_count: 1
over_limit: false
hold_requested: false
warned_reserve: false
