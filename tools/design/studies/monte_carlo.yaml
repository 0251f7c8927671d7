# imp_design sweep tools/design/studies/monte_carlo.yaml --runs 200 --seed 1: the paper's PD
# (23) and Tanh-D (24) with Table 3's gains, compared paired over draws of what the rig does not
# know exactly (docs/profiles.md gives the profile's central values).
config: ../../../deploy/config/paper_experiment.yaml
profile: rig
laws: [pd, tanhd]
uncertain:
  coulomb_scale: {normal: [1.2, 0.1]}    # Coulomb friction drift (temperature, position), per joint
  inertia_scale: {normal: [1.04, 0.02]}  # identification error of I1, I2, per joint
  wall_x_m: {uniform: [0.975, 0.985]}    # "approximately at 0.98 m"
  sensor_seed: true                      # a new F/T noise sequence per run
