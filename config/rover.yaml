# The paper's rover (150 kg, 1.2 m x 2.0 m with panels, base load 100 W, cap 200 W) on the
# Moon, in the scenario schema (../shared/scenario-reference.yaml): a scenario file may
# carry the same sections. Every number with its source or reasoning; the paper gives no
# I_z, C0-C2, speeds or battery, so those are derived here and say so.

terrain:
  gravity_m_s2: 1.62        # lunar surface gravity (NASA lunar fact sheet: 1.62 m/s^2)

rover:
  mass_kg: 150.0            # the paper, V.A
  inertia_z_kg_m2: 68.0     # derived: uniform box 1.2 m x 2.0 m, I_z = m (l^2 + w^2) / 12 = 150 * 5.44 / 12
  resistance:
    c0_n: 36.0              # derived: rolling resistance 0.15 of the lunar weight, 0.15 * 150 * 1.62 = 36.5 N
                            #   (0.1-0.2 for wheels in loose regolith, Wong, Theory of Ground Vehicles)
    c1_n_s_m: 20.0          # derived: speed-dependent sinkage and bulldozing losses, about half of C0 per m/s
    c2_n_s2_m2: 5.0         # derived: small quadratic soil-deformation term (no air drag on the Moon)
  limits:
    v_max_m_s: 1.0          # derived: planetary rovers drive 0.05-0.2 m/s; the paper's trajectories
                            #   reach ~1 m/s to exercise the cap (its 235 W baselines need it)
    a_lon_max_m_s2: 0.5     # derived: traction limit ~ 0.3 g_moon = 0.49 m/s^2
    a_lat_max_m_s2: 0.5     # derived: same friction budget sideways
    omega_max_rad_s: 0.8    # derived: wheel speed at 1 m/s on a 2 m track turning in place
    tilt_max_deg: 25.0      # derived: static stability margin of a 2 m track, centre of mass ~0.6 m high
    step_max_m: 0.25        # derived: about the wheel radius of a rover this size
  footprint_m: {length: 1.2, width: 2.0}   # the paper, V.A (width with the solar panels)

power:
  base_w:                   # the paper: 100 W in all; its split (III.D) is ours
    perception: 30.0        # LiDAR and its processing
    planning: 20.0          # onboard computer, planning
    control: 10.0           # motor controllers at idle, NMPC
    misc: 40.0              # thermal control, communication, housekeeping
  rtg_w: 110.0              # derived: a 200 W cap (the paper) = RTG + solar; MMRTG-class output ~110 W
  rtg_half_life_years: null # null: constant (the paper); 87.7 for Pu-238 fuel decay
  solar_w: 90.0             # derived: 200 W cap - 110 W RTG, constant as in the paper
  limit_w: null             # null: rtg_w + solar_w = 200 W, the paper's cap
  regenerative: false       # braking power is neither drawn nor returned to the bus
  regeneration_blend_w: 0.5 # C1 blend of max(P_mot, 0) on (0, 0.5 W): exact at rest, within 0.074 W inside
  battery:
    capacity_wh: 500.0      # derived: a few hours of the base load at night
    soc0: 0.9
    reserve: 0.2            # the energy constraint keeps 20 % in reserve
    max_discharge_w: 0.0    # 0: P_avail is the hard cap (the paper); >0 lets the battery add to it
    charge_efficiency: 0.95 # typical Li-ion round trip ~0.9, split between charge and discharge
    discharge_efficiency: 1.0
