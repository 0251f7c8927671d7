# The two-computer layout on emulated hosts with the Fast DDS discovery server: imp_deploy starts
# `fastdds discovery` on the robot host, every Fast DDS participant is its client, and none sends
# SPDP to peers or to multicast. A component given `vendor: cyclone` discovers by unicast peers
# instead (the server ignores other vendors) and imp_deploy starts imp_bridge beside the server
# to join it to the clients (docs/deploy.md).
name: two_hosts_server
domain: 0
clock: lockstep
discovery: server           # unicast | multicast | server
discovery_server: {host: robot, port: 11811}
security: off               # Fast DDS 2.9's discovery server has no DDS Security (docs/security.md)
config: ../config/paper_experiment.yaml
launcher: robot
hosts:
  robot:
    reach: netns robot
    address: 10.77.0.2
  sensor:
    reach: netns sensor
    address: 10.77.0.3
components:
  force_sensor: {host: sensor}
  joint_io: {host: robot}
  impedance_controller: {host: robot}
  trajectory_generator: {host: robot}
  plant: {host: robot}
