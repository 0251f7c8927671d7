# two_hosts_ssh.yaml with an ssh_config file of the sensor host and Cyclone as default vendor of
# that host. (The plan only names the file, so any existing file stands for it.)
name: ssh_config
clock: wall
security: off       # mixed vendors cannot run secure (docs/security.md, "Mixed vendors")
config: ../../../deploy/config/paper_experiment.yaml
launcher: robot
hosts:
  robot:
    reach: local
    address: 192.168.1.10
  sensor:
    reach: ssh imp@sensorbox
    address: 192.168.1.11
    vendor: cyclone
    ssh_config: server_mixed.yaml
components:
  force_sensor: {host: sensor}
  joint_io: {host: robot}
  impedance_controller: {host: robot}
  trajectory_generator: {host: robot}
  plant: {host: robot}
