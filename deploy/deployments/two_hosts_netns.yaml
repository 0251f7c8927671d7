# The paper's two computers, emulated on this machine by two network namespaces (deploy/hosts.sh)
# on a private bridge: every DDS packet stays on the host's own veth (10.77.0.0/24) or lo.
name: two_hosts_netns
domain: 0
clock: lockstep
discovery: unicast          # unicast (initial peers, no multicast) | multicast
config: ../config/paper_experiment.yaml
launcher: robot             # where imp_run (readiness, run command, scoring) joins the domain
hosts:
  robot:
    reach: netns robot      # namespace imp-robot, created on `up`, removed on `down`
    address: 10.77.0.2
  sensor:
    reach: netns sensor
    address: 10.77.0.3
components:
  force_sensor: {host: sensor}
  joint_io: {host: robot}
  impedance_controller: {host: robot}
  trajectory_generator: {host: robot}
  plant: {host: robot}      # beside the hardware it stands for (arm and its encoder/torque I/O)
