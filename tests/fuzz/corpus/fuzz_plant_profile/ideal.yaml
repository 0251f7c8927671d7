# ideal: the plant is exactly the controller's nominal model and every sensor is perfect.
# With it all three laws should track almost perfectly (DESIGN §6); it checks the mathematics.
description: perfect model, exact encoders with velocity, noiseless F/T, frictionless wall
payload_kg: 0.0
inertia_scale: [1.0, 1.0]
coulomb_scale: [1.0, 1.0]
viscous_scale: [1.0, 1.0]
encoder: {counts_per_rev: 0, reports_velocity: true}
ft: {noise_std: [0, 0, 0, 0, 0, 0], offset: [0, 0, 0, 0, 0, 0], seed: 1}
wall: {mu: 0.0, damping_Ns_m: 0.0}
