# imp_design sweep tools/design/studies/gains.yaml: Table 3's Kp and Kv around the paper's
# values, for the paper's PD (23) and Tanh-D (24) and a saturated PD, on the rig profile.
config: ../../../deploy/config/paper_experiment.yaml
profile: rig
laws: [pd, tanhd, {name: sat_pd, params: {delta_m: 0.02}}]
gains:
  Kp: [300, 600, 1200]
  Kv: {from: 30, to: 90, steps: 3}
