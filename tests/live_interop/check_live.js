// Connects to imp_live (retrying until it listens) with Foxglove's own client (@foxglove/ws-protocol over the `ws`
// package), subscribes to every advertised channel and decodes each message with the channel's
// OMG IDL schema (@foxglove/omgidl-parser + @foxglove/omgidl-serialization).
//
//   node check_live.js ws://127.0.0.1:PORT TIMEOUT_S
//
// Checks, until all hold (or fails after TIMEOUT_S): serverInfo and one advertise of every topic
// with encoding cdr / schemaEncoding omgidl; JointState from joint_io with header.seq increasing,
// each one's message time its stamp, q_rad changing and finite; ControllerState with a law
// name; Diagnostics from the system's processes. Prints a JSON summary; exit 1 with the reason on the first failure.
"use strict";

const WebSocket = require("ws");
const { FoxgloveClient } = require("@foxglove/ws-protocol");
const { parseIDL } = require("@foxglove/omgidl-parser");
const { MessageReader } = require("@foxglove/omgidl-serialization");

const [url, secondsText] = process.argv.slice(2);
const seconds = Number(secondsText || 5);
const EXPECTED_TOPICS = [
  "imp/joint_state", "imp/joint_command", "imp/wrench", "imp/cartesian_setpoint",
  "imp/controller_state", "imp/mode_command", "imp/diagnostics", "sim/plant_joints",
  "sim/plant_wrench", "sim/actuator_command", "sim/plant_truth",
];
const PROCESSES = ["plant", "force_sensor", "joint_io", "trajectory_generator",
  "impedance_controller"];

function fail(why) {
  console.error(`check_live: FAIL: ${why}`);
  process.exit(1);
}
const header = (m) => m.header ?? m._header;

const channels = new Map();  // subscription id -> {topic, reader}
const counts = {};
const joint = [];
const diagnostics = new Set();
const laws = new Set();
let serverInfo = null;
const statuses = [];

/** Connects, retrying every 100 ms while imp_live is not listening yet. */
function connect() {
  const client = new FoxgloveClient({
    ws: new WebSocket(url, [FoxgloveClient.SUPPORTED_SUBPROTOCOL]),
  });
  let open = false;
  client.on("open", () => { open = true; });
  client.on("error", (e) => { if (open) fail(`client error: ${e.message ?? e}`); });
  client.on("close", () => { if (!open) setTimeout(connect, 100); });
  client.on("serverInfo", (info) => { serverInfo = info; });
  client.on("status", (s) => statuses.push(s));
  client.on("advertise", (list) => {
    for (const c of list) {
      if (c.encoding !== "cdr") fail(`${c.topic}: encoding ${c.encoding}`);
      if (c.schemaEncoding !== "omgidl") fail(`${c.topic}: schemaEncoding ${c.schemaEncoding}`);
      const reader = new MessageReader(c.schemaName, parseIDL(c.schema));
      channels.set(client.subscribe(c.id), { topic: c.topic, reader });
    }
  });
  client.on("message", ({ subscriptionId, timestamp, data }) => {
    const ch = channels.get(subscriptionId);
    if (!ch) fail(`message on unknown subscription ${subscriptionId}`);
    const bytes = new Uint8Array(data.buffer, data.byteOffset, data.byteLength);
    const msg = ch.reader.readMessage(bytes);
    counts[ch.topic] = (counts[ch.topic] ?? 0) + 1;
    const h = header(msg);
    if (!h || typeof h.source !== "string") fail(`${ch.topic}: no header`);
    // The message time is the recorder's log time: a stamped sample's own stamp (run time).
    if (ch.topic === "imp/joint_state" && timestamp !== BigInt(h.stamp_ns)) {
      fail(`JointState message time ${timestamp} ns is not its stamp ${h.stamp_ns} ns`);
    }
    if (ch.topic === "imp/joint_state") {
      if (h.source !== "joint_io") fail(`JointState from '${h.source}'`);
      if (!msg.q_rad.every(Number.isFinite)) fail(`JointState q_rad ${msg.q_rad}`);
      joint.push({ seq: BigInt(h.seq), stamp: BigInt(h.stamp_ns), t: msg.t_s,
                   q: Array.from(msg.q_rad) });
    }
    if (ch.topic === "imp/controller_state") laws.add(msg.law);
    if (ch.topic === "imp/diagnostics") diagnostics.add(msg.component ?? msg._component);
  });
  return client;
}
connect();

/** The first check still failing, or null once everything holds. */
function pending() {
  if (!serverInfo) return "no serverInfo";
  if (serverInfo.name !== "imp_live") fail(`serverInfo name ${serverInfo.name}`);
  const topics = [...channels.values()].map((c) => c.topic).sort();
  if (JSON.stringify(topics) !== JSON.stringify([...EXPECTED_TOPICS].sort())) {
    return `advertised ${topics.join(",")}`;
  }
  if (joint.length < 20) return `only ${joint.length} JointState messages`;
  for (let i = 1; i < joint.length; i++) {
    if (joint[i].seq <= joint[i - 1].seq) fail(`JointState seq ${joint[i].seq} after ${joint[i - 1].seq}`);
    if (joint[i].stamp < joint[i - 1].stamp) fail("JointState stamp went back");
  }
  const first = joint[0].q, last = joint[joint.length - 1].q;
  const moved = Math.hypot(last[0] - first[0], last[1] - first[1]);
  if (!(moved > 1e-3)) {
    return `q_rad did not change in ${joint.length} JointStates, t = ${joint[0].t} .. ` +
      `${joint[joint.length - 1].t} s: ${first} -> ${last}`;
  }
  if (laws.size === 0) return "no ControllerState";
  if ([...laws].some((l) => !l)) fail(`ControllerState laws ${[...laws]}`);
  for (const p of ["joint_io", "impedance_controller"]) {
    if (!diagnostics.has(p)) return `no Diagnostics from ${p} (got ${[...diagnostics]})`;
  }
  for (const d of diagnostics) if (!PROCESSES.includes(d)) fail(`Diagnostics from '${d}'`);
  return null;
}

const deadline = Date.now() + seconds * 1000;
const timer = setInterval(() => {
  const why = pending();
  if (why && Date.now() < deadline) return;
  if (why) fail(`after ${seconds} s: ${why}`);
  clearInterval(timer);
  console.log(JSON.stringify({
    counts, joint_states: joint.length, q_first: joint[0].q, q_last: joint[joint.length - 1].q,
    laws: [...laws], diagnostics: [...diagnostics].sort(), metadata: serverInfo.metadata,
    statuses: statuses.map((s) => s.message),
  }));
  process.exit(0);
}, 100);
