# expect: 2: missing key 'stop_order'
components: [plant, joint_io]
device_boxes: []
qos_classes: [periodic]
qos_keys: [reliable]
topics:
  - {name: imp/joint_state, type: JointState, qos: periodic, writers: 1}
