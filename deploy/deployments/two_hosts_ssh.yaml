# Two real machines reached over ssh (see docs/deploy.md for the set-up). The binaries and the
# configuration must exist at the same paths on both machines, or the sensor machine has the
# project installed and says where (prefix: below); addresses are the machines' own.
name: two_hosts_ssh
domain: 0
clock: wall
discovery: unicast
config: ../config/paper_experiment.yaml
launcher: robot
hosts:
  robot:
    reach: local
    address: 192.168.1.10
  sensor:
    reach: ssh imp@192.168.1.11   # started by deploy/ssh_run.py (stop = SIGTERM over there)
    address: 192.168.1.11
    # ssh_config: ssh_config      # optional: ssh -F FILE (key, port, known hosts) for this host
    # prefix: /usr                # optional: the project installed there (docs/install.md)
components:
  force_sensor: {host: sensor}
  joint_io: {host: robot}
  impedance_controller: {host: robot}
  trajectory_generator: {host: robot}
  plant: {host: robot}
