# The paper's two computers with both real driver paths: the sensor host runs imp_netft_emulator
# (an ATI Net F/T box on its loopback) and force_sensor --device netft; the robot host runs
# imp_udp_image_emulator (an I/O box speaking the UDP process image, on its loopback, whose
# encoders and amplifiers are the plant's) and joint_io with the udp_image plug-in, and the rest.
# Wall clock (both boxes cycle in real time). A real sensor and arm: leave `device` out here and
# set force_sensor.device/netft.address and joint_io.device {plugin, params} in the hosts'
# configuration (README, docs/hardware.md).
name: two_hosts_drivers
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
  force_sensor: {host: sensor, device: netft}   # + imp_netft_emulator, the F/T box
  joint_io: {host: robot, device: udp_image}    # + imp_udp_image_emulator, the I/O box
  impedance_controller: {host: robot}
  trajectory_generator: {host: robot}
  plant: {host: robot}      # beside the hardware it stands for (arm and its encoder/torque I/O)
