# expect: 2: 'modes' is declared in the IDL now
components: [plant]
qos_classes: [periodic]
qos_keys: [reliable]
topics:
  - {name: imp/joint_state, type: JointState, qos: periodic, writers: 1}
modes: {0: starting}
