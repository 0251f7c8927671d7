# QoS of every stream, one file for Fast DDS and Cyclone DDS alike (DESIGN §3). Deadlines are
# offered by writers and requested by readers with the same value, so that both sides notice.
# `*_periods` are multiples of timing.h_s; `*_s` are seconds. Periodic writers assert their
# liveliness by writing (manual_by_topic): with automatic liveliness Fast DDS 2.9 keeps a killed
# process's writers alive as long as any other automatic writer is (Fast-DDS issue #4373).
wall:
  periodic:     # JointState, JointCommand, Wrench, CartesianSetpoint, plant I/O
    {reliable: false, history: 1, deadline_periods: 2, lease_periods: 10, liveliness: manual_by_topic}
  state:        # ControllerState, plant truth
    {reliable: false, history: 1}
  diagnostics:
    {reliable: false, history: 1}
  command:      # ModeCommand (arming), configuration
    {reliable: true, history: 1, transient_local: true}
lockstep:
  # Simulated time: nothing may be lost, and wall-clock gaps (a slow machine) are not faults,
  # so deadlines are generous. Transient local: a Cyclone reader of a Fast DDS writer may
  # otherwise skip the first samples written right after matching.
  # CartesianSetpoint (class periodic_ahead) takes this too, with a history of 2: setpoint k + 1
  # is written on JointState k, when the controller may not have received setpoint k yet (only
  # k - 1: its command k - 1 came before JointState k). A keep-last 1 writer would then replace
  # a k not yet delivered (Fast DDS drops the oldest sample, acknowledged or not: a lost datagram
  # could no longer be repaired). A `periodic_ahead:` entry of its own here overrides that (the
  # loader refuses a history below 2; docs/qos.md).
  periodic:
    {reliable: true, history: 1, transient_local: true, deadline_s: 2.0, lease_s: 10.0,
     liveliness: manual_by_topic}
  # The scorer must see every ControllerState: reliable, and the last 1,000 kept (0.1-0.5 s of
  # lockstep; it keeps up step by step). Not keep-all: a reader killed mid-run (the recorder, the
  # live view) never acknowledges, and a keep-all writer then stalls (Cyclone: its writes time
  # out and the controller exits; Fast DDS 2.9: the stop livelocks in the writer's gap filling).
  state:
    {reliable: true, history: 1000, transient_local: true}
  diagnostics:
    {reliable: false, history: 1}
  command:
    {reliable: true, history: 1, transient_local: true}
