# Simulated time, published on /clock when use_sim_time is true.
builtin_interfaces/Time clock
