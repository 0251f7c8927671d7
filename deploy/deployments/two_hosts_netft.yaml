# The paper's two computers with the real driver path: the sensor host runs imp_netft_emulator (an
# ATI Net F/T box on its loopback, serving the plant's wrench) and force_sensor --device netft, which
# reads it over RDT/UDP as it would a real box; the robot host runs the rest. Wall clock (a box
# streams in real time). A real sensor: leave `device` out here and set force_sensor.device: netft
# and force_sensor.netft.address in the sensor host's configuration (docs/hardware.md).
name: two_hosts_netft
domain: 0
clock: wall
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
  force_sensor: {host: sensor, device: netft}   # + imp_netft_emulator, the box
  joint_io: {host: robot}
  impedance_controller: {host: robot}
  trajectory_generator: {host: robot}
  plant: {host: robot}      # beside the hardware it stands for (arm and its encoder/torque I/O)
