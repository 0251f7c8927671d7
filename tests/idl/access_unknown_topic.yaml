# expect: 53: access: plant: unknown topic 'sim/plant_pose'
# The system's contract besides the message types of impedance.idl: the processes, the topics
# (name, message type, QoS class of deploy/config/qos.yaml, writers in the paper's system), the
# QoS keys of one stream class and who may publish and subscribe what (the process modes and
# the run commands are enums of impedance.idl).
# One source for C++ (headers generated at build time by idl/generate.py) and for Python
# (deploy/, which reads this file).

components: [plant, force_sensor, joint_io, trajectory_generator, impedance_controller]

# The emulated hardware boxes imp_run starts beside their client (--device netft, --joint-device
# udp_image); they publish no Diagnostics.
device_boxes: [netft_emulator, udp_image_emulator]

# The order every process is stopped in when a run ends (imp_run's stop sequence; ssh_run.py's
# --stop-rank on an ssh host): joint_io first — the loop's clock, so that no cycle runs on the
# inputs of a process already gone (the controller would rightly hold the arm on a stale
# Wrench) — then the controller, the trajectory, the sensor side and the boxes, the plant (the
# hardware) last. Every component and box exactly once (idl/generate.py refuses anything else).
stop_order: [joint_io, impedance_controller, trajectory_generator, force_sensor, netft_emulator,
             udp_image_emulator, plant]

vendors: [fastdds, cyclone]

# Stream classes of qos.yaml, each with the keys it accepts. periodic_ahead: a periodic stream
# written ahead of the step it is for (lockstep: the setpoint of step k + 1 on JointState k).
qos_classes: [periodic, periodic_ahead, state, diagnostics, command]
qos_keys: [reliable, history, transient_local, deadline_periods, deadline_s, lease_periods,
           lease_s, liveliness]

# In declaration order; `writers` counts the writers of the paper's system (imp_run and its five
# processes) on the topic, for the recorder's ready check.
topics:
  - {name: imp/joint_state,        type: JointState,        qos: periodic,    writers: 1}
  - {name: imp/joint_command,      type: JointCommand,      qos: periodic,    writers: 1}
  - {name: imp/wrench,             type: Wrench,            qos: periodic,    writers: 1}
  - {name: imp/cartesian_setpoint, type: CartesianSetpoint, qos: periodic_ahead, writers: 1}
  - {name: imp/controller_state,   type: ControllerState,   qos: state,       writers: 1}
  - {name: imp/mode_command,       type: ModeCommand,       qos: command,     writers: 1}
  - {name: imp/diagnostics,        type: Diagnostics,       qos: diagnostics, writers: 5}
  # The simulated hardware's raw I/O (what a driver reads from a card).
  - {name: sim/plant_joints,       type: PlantJoints,       qos: periodic,    writers: 1}
  - {name: sim/plant_wrench,       type: PlantWrench,       qos: periodic,    writers: 1}
  - {name: sim/actuator_command,   type: ActuatorCommand,   qos: periodic,    writers: 1}
  - {name: sim/plant_truth,        type: PlantTruth,        qos: state,       writers: 1}

# DDS Security: what each identity may publish and subscribe (`imp_deploy keys` writes one signed
# permissions document per identity from this table; everything else is denied). The five
# components, the operator (imp_run and imp_deploy: readiness, run/stop, scoring) and the tools.
# Every component also publishes imp/diagnostics and subscribes imp/mode_command (`all`).
access:
  all:                  {publish: [imp/diagnostics], subscribe: [imp/mode_command]}
  plant:                {publish: [sim/plant_joints, sim/plant_pose, sim/plant_truth],
                         subscribe: [sim/actuator_command]}
  force_sensor:         {publish: [imp/wrench], subscribe: [sim/plant_wrench]}
  joint_io:             {publish: [imp/joint_state, sim/actuator_command],
                         subscribe: [imp/joint_command, sim/plant_joints]}
  trajectory_generator: {publish: [imp/cartesian_setpoint], subscribe: [imp/joint_state]}
  impedance_controller: {publish: [imp/joint_command, imp/controller_state],
                         subscribe: [imp/joint_state, imp/wrench, imp/cartesian_setpoint]}
  # The operator reads the plant's ground truth only to score a simulated run; it publishes
  # Diagnostics only about an observer (recorder, live view, bridge) that failed.
  operator:             {publish: [imp/mode_command, imp/diagnostics],
                         subscribe: [imp/controller_state, imp/diagnostics, sim/plant_truth]}
  # The recorder reads every topic (the simulated hardware's too) and may write none.
  recorder:             {publish: [], subscribe: ["*"]}
  # The emulated boxes stand in for hardware: each is the plant's side of its device.
  netft_emulator:       {publish: [imp/diagnostics], subscribe: [sim/plant_wrench, imp/mode_command]}
  udp_image_emulator:   {publish: [imp/diagnostics, sim/actuator_command],
                         subscribe: [sim/plant_joints, imp/mode_command]}
  # imp_bridge forwards every topic each way between its two participants (same identity on both).
  bridge:               {publish: ["*"], subscribe: ["*"]}
  # imp_replay feeds a recording's sensor, setpoint and mode streams to a fresh controller and
  # reads its answers; it may never command the arm (no imp/joint_command, no sim/*).
  replay:               {publish: [imp/joint_state, imp/wrench, imp/cartesian_setpoint,
                                   imp/mode_command, imp/diagnostics],
                         subscribe: [imp/joint_command, imp/controller_state]}
