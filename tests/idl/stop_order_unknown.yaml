# expect: 8: stop_order: unknown process 'recorder'
components: [plant, joint_io]
device_boxes: [netft_emulator]
qos_classes: [periodic]
qos_keys: [reliable]
topics:
  - {name: imp/joint_state, type: JointState, qos: periodic, writers: 1}
stop_order: [joint_io, recorder, netft_emulator, plant]
