# rig: what the controller of the paper's real set-up did not know. Every value is a physical
# estimate, not a fit to the paper's results; docs/profiles.md gives the argument for each.
description: CICESE arm with F/T sensor and tool, identified-model errors, real sensors, wooden wall
# The identified m2, lc2, I2 are taken to include the mounted sensor and tool (no extra payload).
payload_kg: 0.0
# Least-squares identification of direct-drive arms leaves a few percent on the inertias.
inertia_scale: [1.04, 1.04]
# Coulomb friction of direct-drive motors drifts with temperature and position; a fifth of it is
# left unmodelled (the published values are a calibration-day mean).
coulomb_scale: [1.2, 1.2]
viscous_scale: [1.0, 1.0]
# The friction's smooth sign is the nominal one: below ~0.05 rad/s direct-drive bearings are in
# the pre-sliding (Dahl) regime, which a sharper sign would not describe better.
coulomb_epsilon_rad_s: 0.0
# Table 1: 1,024,000 counts/rev incremental encoders; velocity by backward difference in joint_io.
encoder: {counts_per_rev: 1024000, reports_velocity: false}
# ATI Gamma SI-130-10: resolution 1/40 N (fx, fy), 1/20 N (fz), 1/800 N·m; noise of the order of
# the resolution. Power-on offsets of a few newtons, removed by force_sensor's bias estimate.
ft:
  noise_std: [0.025, 0.025, 0.05, 0.00125, 0.00125, 0.00125]
  offset: [1.5, -0.8, 3.0, 0.05, -0.03, 0.02]
  seed: 20121136
# Aluminium/steel tool tip sliding on varnished wood: Coulomb coefficient about 0.3; a little
# structural damping in the wooden wall.
wall: {mu: 0.3, damping_Ns_m: 10.0}
