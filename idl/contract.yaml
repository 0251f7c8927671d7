# The system's contract besides the message types of impedance.idl: the processes, the topics
# (name, message type, QoS class of deploy/config/qos.yaml, writers in the paper's system), the
# QoS keys of one stream class, the process modes and the run commands.
# One source for C++ (headers generated at build time by idl/generate.py) and for Python
# (deploy/, which reads this file).

components: [plant, force_sensor, joint_io, trajectory_generator, impedance_controller]

vendors: [fastdds, cyclone]

# Stream classes of qos.yaml, each with the keys it accepts.
qos_classes: [periodic, state, diagnostics, command]
qos_keys: [reliable, history, transient_local, deadline_periods, deadline_s, lease_periods,
           lease_s, liveliness]

# In declaration order; `writers` counts the writers of the paper's system (imp_run and its five
# processes) on the topic, for the recorder's ready check.
topics:
  - {name: imp/joint_state,        type: JointState,        qos: periodic,    writers: 1}
  - {name: imp/joint_command,      type: JointCommand,      qos: periodic,    writers: 1}
  - {name: imp/wrench,             type: Wrench,            qos: periodic,    writers: 1}
  - {name: imp/cartesian_setpoint, type: CartesianSetpoint, qos: periodic,    writers: 1}
  - {name: imp/controller_state,   type: ControllerState,   qos: state,       writers: 1}
  - {name: imp/mode_command,       type: ModeCommand,       qos: command,     writers: 1}
  - {name: imp/diagnostics,        type: Diagnostics,       qos: diagnostics, writers: 5}
  # The simulated hardware's raw I/O (what a driver reads from a card).
  - {name: sim/plant_joints,       type: PlantJoints,       qos: periodic,    writers: 1}
  - {name: sim/plant_wrench,       type: PlantWrench,       qos: periodic,    writers: 1}
  - {name: sim/actuator_command,   type: ActuatorCommand,   qos: periodic,    writers: 1}
  - {name: sim/plant_truth,        type: PlantTruth,        qos: state,       writers: 1}

# Process modes as carried in Diagnostics.mode and JointState.mode (value: name).
modes: {0: starting, 1: ready, 2: running, 3: safe-stop, 4: fault}

# ModeCommand.command values.
commands: {1: run, 2: stop}
