# two_hosts_netns.yaml with multicast, a Cyclone force sensor with its own environment, a host
# environment, a deployment environment, a component config of its own and a profile. (The plan
# only names the files, so any existing file stands for the plant's config.)
name: mixed_multicast
domain: 3
clock: lockstep
discovery: multicast
security: off       # mixed vendors cannot run secure (docs/security.md, "Mixed vendors")
config: ../../../deploy/config/paper_experiment.yaml
launcher: robot
profile: nominal
env: {C: 3.5}
hosts:
  robot:
    reach: netns robot
    address: 10.77.0.2
  sensor:
    reach: netns sensor
    address: 10.77.0.3
    env: {B: two}
components:
  force_sensor: {host: sensor, vendor: cyclone, env: {A: 1}}
  joint_io: {host: robot}
  impedance_controller: {host: robot}
  trajectory_generator: {host: robot}
  plant: {host: robot, config: ../../../deploy/config/qos.yaml}
