# expect: 8: stop_order: plant missing (every component and device box exactly once)
components: [plant, joint_io]
device_boxes: []
qos_classes: [periodic]
qos_keys: [reliable]
topics:
  - {name: imp/joint_state, type: JointState, qos: periodic, writers: 1}
stop_order: [joint_io]
