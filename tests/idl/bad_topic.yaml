# expect: 6: type Pose is not a message
components: [plant]
qos_classes: [periodic]
qos_keys: [reliable]
topics:
  - {name: imp/pose, type: Pose, qos: periodic, writers: 1}
