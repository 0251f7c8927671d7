# The paper's experiment (Mendoza et al. 2012, §4): one file for the whole system, a section per
# component. Units are in the key names.

# Nominal model of the CICESE direct-drive arm (DESIGN §5) used by the controller and the
# trajectory generator. The plant's true arm is this model perturbed by plant.profile.
robot:
  m1_kg: 23.902
  m2_kg: 3.880
  lc1_m: 0.091
  lc2_m: 0.048
  I1_kgm2: 1.266
  I2_kgm2: 0.093
  l1_m: 0.45
  l2_m: 0.68          # elbow to contact point: implied by the paper's Cartesian end points
  g_m_s2: 9.81
  fv_Nms_rad: [2.288, 0.175]
  fc_Nm: [7.17, 1.734]
  coulomb_epsilon_rad_s: 0.05   # smooth sign of the friction compensation

timing:
  h_s: 0.0025         # the paper's sample period
  duration_s: 10.0    # T_e of eqs. (29)-(30)

trajectory:           # eq. (26): (5°, −5°) → (115°, −28°) in t_f = 10 s
  segments:
    - {t0_s: 0.0, tf_s: 10.0, q0_deg: [5.0, -5.0], qf_deg: [115.0, -28.0]}

controller:
  law: pd             # pd (23), tanhd (24), hogan (25), or any registered potential, also as
                      # {name: sat_pd, params: {delta_m: 0.02}} (docs/design.md)
  gains:              # Table 3; [a, b] is diag(a, b)
    Kp: [600, 600]
    Kv: [60, 60]
    Kd: [10, 10]
    Bd: [25, 25]
    Md: [2, 2]
  singularity: {sigma_threshold_m: 0.01, max_damping_m: 0.05}
  force_in_sensor_frame: true
  safety:                       # when impedance control must not go on (docs/safety.md)
    max_contact_force_N: 80.0   # the paper's peaks are below 40 N
    max_impedance_error_m: 0.5  # Hogan's law reaches 0.27 m under the rig profile
    max_age_periods: 8.0        # Wrench or setpoint older than 8 h (20 ms) is stale: safe hold if
                                # sustained (over 2 h it is already counted as a deadline miss)
    event_limit: 3              # consecutive events before the safe hold
    stop_near_singular: true

joint_io:
  tau_limit_Nm: [150.0, 15.0]   # Table 1
  velocity_cutoff_hz: 0         # 0: plain backward difference, as in the paper
  safety:                       # the last line of defence (docs/safety.md)
    out_of_range_factor: 10.0   # |tau| beyond 10x the limit is a corrupt command, not saturated
                                # (Hogan asks for 3.5x at impact: that is saturated)
    max_age_periods: 2.0        # a command answering a JointState older than 2 h is stale
    controller_source: impedance_controller
    missed_limit: 4             # consecutive missed/invalid commands before the safe reaction:
                                # 4 periods = the 2 h deadline plus two periods
    device_lost_periods: 8      # wall: no new encoder sample for 8 periods (20 ms): the device
                                # stream is lost, safe reaction at once (docs/safety.md)
    damping_Nms_rad: [20.0, 2.0]  # safe reaction: tau = g(q) - D qd
    max_torque_rate_Nm_s: [60000.0, 2000.0]  # |dtau/dt| per joint [N.m/s]: the laws need up to
                                # 24900 (Hogan's impact) / 770, so 2.4x / 2.6x margin

force_sensor:
  bias_samples: 200             # 0.5 s in free space at start-up
  range: [130, 130, 400, 10, 10, 10]   # Table 2
  device: sim                   # sim: the plant's sensor model; netft: an ATI Net F/T over RDT
                                # (docs/hardware.md); --device overrides it
  stale_after_ms: 10            # wall clock: a device sample older than 4 h is not published,
                                # so a silent device meets the controller's max_age_periods
  netft:                        # device: netft (imp_netft_emulator serves the same keys)
    address: 127.0.0.1          # the box; a real one: its IP address
    port: 49152                 # RDT's UDP port
    counts_per_force: 1000000   # counts per N: the box's calibration page (netftapi2.xml cfgcpf)
    counts_per_torque: 1000000  # counts per N.m (cfgcpt)
    status_error_mask: 0xFFFFFFFF   # status bits that make a record unusable
    restart_after_ms: 50        # silence before the start request is sent again

plant:
  profile: rig                  # sim/profiles/<name>.yaml: ideal or rig
  substeps: 20                  # RK4 steps per period (h/20 = 125 µs)
  command_watchdog_s: 0.1       # wall: the amplifiers brake after 100 ms without a torque command
                                # (40 ms braked spuriously at start-up on two emulated hosts here)
  wall:
    point_m: [0.98, 0.0]        # x_e
    normal: [1.0, 0.0]
    k_e_N_m: 10000.0            # eq. (6)
