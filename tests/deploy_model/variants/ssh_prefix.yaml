# two_hosts_ssh.yaml with the project installed under /opt/impedance_dds on the sensor host: its
# process runs /opt/impedance_dds/bin/imp_force_sensor and reads the configuration and QoS file
# of that prefix's share/impedance_dds (the launcher's data files, mapped), not the launcher's paths.
name: ssh_prefix
clock: wall
config: ../../../deploy/config/paper_experiment.yaml
launcher: robot
hosts:
  robot:
    reach: local
    address: 192.168.1.10
  sensor:
    reach: ssh imp@sensorbox
    address: 192.168.1.11
    prefix: /opt/impedance_dds
components:
  force_sensor: {host: sensor}
  joint_io: {host: robot}
  impedance_controller: {host: robot}
  trajectory_generator: {host: robot}
  plant: {host: robot}
