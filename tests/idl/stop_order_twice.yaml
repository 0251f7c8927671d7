# expect: 8: stop_order: 'joint_io' is named 2 times
components: [plant, joint_io]
device_boxes: []
qos_classes: [periodic]
qos_keys: [reliable]
topics:
  - {name: imp/joint_state, type: JointState, qos: periodic, writers: 1}
stop_order: [joint_io, plant, joint_io]
