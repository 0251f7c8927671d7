# two_hosts_server.yaml with a Cyclone force sensor: imp_bridge joins it to the server's clients.
name: server_mixed
domain: 0
clock: lockstep
discovery: server           # unicast | multicast | server
discovery_server: {host: robot, port: 11811}
config: ../../../deploy/config/paper_experiment.yaml
launcher: robot
hosts:
  robot:
    reach: netns robot
    address: 10.77.0.2
  sensor:
    reach: netns sensor
    address: 10.77.0.3
components:
  force_sensor: {host: sensor, vendor: cyclone}
  joint_io: {host: robot}
  impedance_controller: {host: robot}
  trajectory_generator: {host: robot}
  plant: {host: robot}
