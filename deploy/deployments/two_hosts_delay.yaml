# The two-computer layout on routed emulated hosts with 1 ms ± 0.2 ms on the link between them
# (deploy/link_relay.py in the router namespace: this kernel has no netem). Unicast discovery only:
# multicast does not cross the router. Meant for --clock wall.
name: two_hosts_delay
domain: 0
clock: wall
discovery: unicast
config: ../config/paper_experiment.yaml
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
