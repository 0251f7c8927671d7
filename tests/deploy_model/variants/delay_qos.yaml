# two_hosts_delay.yaml with QoS overrides (a *_s value replaces the *_periods one).
name: delay_qos
domain: 0
clock: wall
discovery: unicast
config: ../../../deploy/config/paper_experiment.yaml
launcher: robot
link: {delay_ms: 1.0, jitter_ms: 0.2, loss: 0.0}
hosts:
  robot:
    reach: netns robot
    address: 10.77.1.2
  sensor:
    reach: netns sensor
    address: 10.77.2.2
components:
  force_sensor: {host: sensor}
  joint_io: {host: robot}
  impedance_controller: {host: robot}
  trajectory_generator: {host: robot}
  plant: {host: robot}
qos_override:
  wall:
    periodic: {deadline_s: 0.002}
  lockstep: {state: {history: 3, reliable: false}}
