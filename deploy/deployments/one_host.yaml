# Everything on this machine, DDS on 127.0.0.1 only (no address: loopback-only).
name: one_host
domain: 0
clock: lockstep
discovery: unicast
config: ../config/paper_experiment.yaml
hosts:
  local:
    reach: local
components:
  plant: {host: local}
  force_sensor: {host: local}
  joint_io: {host: local}
  trajectory_generator: {host: local}
  impedance_controller: {host: local}
