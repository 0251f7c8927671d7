// Independent check of an imp_record MCAP file with @mcap/core (not our C++ reader):
//   node check_recording.js FILE [--no-gaps] [--min-messages N] [--topics N] [--steps N]
// Reads the file twice (stream reader with CRC checks, and indexed reader through the summary,
// chunk and message indexes), decodes every payload with its schema (OMG IDL text, XCDR1) and
// checks: both passes agree with the statistics record; each (topic, header.source) has strictly
// increasing header.seq in file order (non-decreasing on the streams that echo the seq they answer)
// and, for reliable channels with --no-gaps, exactly max - min + 1 distinct seqs; MCAP sequence
// equals header.seq; by the recording's schema version (docs/recording.md): 1 (no
// "schema_version"): publish time = header.stamp_ns; 2: the schema names the member `header` (not
// `_header`), the log time is header.stamp_ns wherever the stamp is on the run's clock, every
// message has a publish time (system clock) and the "recording" metadata holds the provenance
// (date_utc, commit, config_sha256, h_s); 3: also every member `mode`, `command` and `law` is an
// IDL enum and every recorded enum value is one of its enumerators; ControllerState values are
// finite; with --steps N (a lockstep run of N steps), each of the streams written once per step
// has at least N messages: none is missing from its start, which no seq gap shows. Prints one
// JSON summary line; exit status 1 on a failure.
"use strict";

const fs = require("fs");
const { McapStreamReader, McapIndexedReader } = require("@mcap/core");
const { parseIDL } = require("@foxglove/omgidl-parser");
const { MessageReader } = require("@foxglove/omgidl-serialization");
const fzstd = require("fzstd");
const lz4js = require("lz4js");

const decompressHandlers = {
  zstd: (buffer, size) => {
    const out = fzstd.decompress(buffer);
    if (BigInt(out.length) !== size) throw new Error(`zstd chunk: ${out.length} != ${size}`);
    return out;
  },
  lz4: (buffer, size) => {
    const out = Uint8Array.from(lz4js.decompress(buffer));
    if (BigInt(out.length) !== size) throw new Error(`lz4 chunk: ${out.length} != ${size}`);
    return out;
  },
};

function fail(message) {
  console.error(`check_recording: FAIL: ${message}`);
  process.exit(1);
}

function parseArgs(argv) {
  const args = { file: undefined, noGaps: false, minMessages: 1, topics: 0, steps: 0 };
  for (let i = 0; i < argv.length; ++i) {
    const a = argv[i];
    if (a === "--no-gaps") args.noGaps = true;
    else if (a === "--min-messages") args.minMessages = Number(argv[++i]);
    else if (a === "--topics") args.topics = Number(argv[++i]);
    else if (a === "--steps") args.steps = Number(argv[++i]);
    else if (!args.file) args.file = a;
    else fail(`unknown argument '${a}'`);
  }
  if (!args.file) fail("usage: node check_recording.js FILE [--no-gaps] [--min-messages N]");
  return args;
}

function header(msg) {
  return msg.header ?? msg._header;
}

function allFinite(value) {
  if (typeof value === "number") return Number.isFinite(value);
  if (Array.isArray(value) || ArrayBuffer.isView(value)) return Array.from(value).every(allFinite);
  return true;
}

async function main() {
  const args = parseArgs(process.argv.slice(2));
  const bytes = new Uint8Array(fs.readFileSync(args.file));

  // Pass 1: stream reader over the whole file, CRCs validated.
  const stream = new McapStreamReader({ decompressHandlers, validateCrcs: true });
  stream.append(bytes);
  const schemas = new Map();
  const channels = new Map();
  const messages = [];
  const metadata = {};
  let statistics;
  for (let r; (r = stream.nextRecord()); ) {
    if (r.type === "Schema") schemas.set(r.id, r);
    else if (r.type === "Channel") channels.set(r.id, r);
    else if (r.type === "Message") messages.push(r);
    else if (r.type === "Metadata") metadata[r.name] = Object.fromEntries(r.metadata);
    else if (r.type === "Statistics") statistics = r;
  }
  if (!stream.done()) fail("the stream reader did not reach a valid footer");
  if (!statistics) fail("no statistics record in the summary");
  if (statistics.messageCount !== BigInt(messages.length)) {
    fail(`statistics say ${statistics.messageCount} messages, the stream has ${messages.length}`);
  }

  // Pass 2: indexed reader (summary, chunk indexes, message indexes), in log-time order.
  const readable = {
    size: async () => BigInt(bytes.length),
    read: async (offset, length) => bytes.subarray(Number(offset), Number(offset + length)),
  };
  const indexed = await McapIndexedReader.Initialize({ readable, decompressHandlers });
  let indexedCount = 0;
  for await (const m of indexed.readMessages({ validateCrcs: true })) {
    if (!indexed.channelsById.has(m.channelId)) fail(`indexed message on unknown channel`);
    ++indexedCount;
  }
  if (indexedCount !== messages.length) {
    fail(`indexed reader found ${indexedCount} messages, the stream reader ${messages.length}`);
  }

  const recording = metadata.recording ?? {};
  const version = Number(recording.schema_version ?? 1);
  if (version >= 2) {
    for (const key of ["date_utc", "commit", "config_sha256", "h_s", "clock", "vendor"]) {
      if (!recording[key]) fail(`schema version ${version}: "recording" metadata has no ${key}`);
    }
  }
  const lockstep = recording.clock === "lockstep";
  const wallStamped = new Set(["imp/diagnostics", "imp/mode_command"]);
  // header.seq echoes the JointState (or plant sample) answered (tools/record/recording_gaps.h).
  const echoTopics = new Set(["imp/joint_command", "imp/controller_state",
                              "imp/cartesian_setpoint", "sim/actuator_command"]);
  // Decoders from the schemas (encoding omgidl, data = IDL text); per channel, its enum members
  // (name -> the enum's values) from schema version 3 on.
  const readers = new Map();
  const enumMembers = new Map();
  for (const [id, ch] of channels) {
    const schema = schemas.get(ch.schemaId);
    if (!schema) fail(`channel ${ch.topic} has no schema`);
    if (schema.encoding !== "omgidl" || ch.messageEncoding !== "cdr") {
      fail(`channel ${ch.topic}: encodings ${schema.encoding}/${ch.messageEncoding}`);
    }
    const idl = new TextDecoder().decode(schema.data);
    const definitions = parseIDL(idl);
    readers.set(id, new MessageReader(schema.name, definitions));
    if (version >= 3) {
      const struct = definitions.find((d) => d.name === schema.name);
      const members = new Map();
      for (const f of struct.definitions) {
        if (["mode", "command", "law"].includes(f.name) && !f.enumType) {
          fail(`${ch.topic}: schema version ${version}: ${schema.name}.${f.name} is not an enum`);
        }
        if (!f.enumType) continue;
        const e = definitions.find((d) => d.name === f.enumType);
        if (!e) fail(`${ch.topic}: enum ${f.enumType} is not in the schema`);
        members.set(f.name, new Set(e.definitions.map((c) => c.value)));
      }
      enumMembers.set(id, members);
    }
  }
  let enumValues = 0;

  // Per (topic, source): seq strictly increasing in file order, and the span.
  const streams = new Map();
  const perTopic = {};
  let controllerStates = 0;
  for (const m of messages) {
    const ch = channels.get(m.channelId);
    const msg = readers.get(m.channelId).readMessage(m.data);
    const h = header(msg);
    if (!h) fail(`${ch.topic}: decoded message has no header`);
    const seq = BigInt(h.seq);
    if (BigInt(m.sequence) !== (seq & 0xffffffffn)) {
      fail(`${ch.topic}: MCAP sequence ${m.sequence} != header.seq ${seq}`);
    }
    if (version < 2 && m.publishTime !== BigInt(h.stamp_ns)) {
      fail(`${ch.topic}: publish time ${m.publishTime} != header.stamp_ns ${h.stamp_ns}`);
    }
    if (version >= 2) {
      if (msg.header === undefined) fail(`${ch.topic}: schema version 2 without a member 'header'`);
      if (m.publishTime < 1600000000n * 1000000000n) {
        fail(`${ch.topic}: publish time ${m.publishTime} is not a system-clock time`);
      }
      const onRunClock = BigInt(h.stamp_ns) !== 0n && !(lockstep && wallStamped.has(ch.topic));
      if (onRunClock && m.logTime !== BigInt(h.stamp_ns)) {
        fail(`${ch.topic}: log time ${m.logTime} != header.stamp_ns ${h.stamp_ns}`);
      }
    }
    for (const [name, values] of enumMembers.get(m.channelId) ?? []) {
      if (!values.has(msg[name])) fail(`${ch.topic}: ${name} = ${msg[name]} is not an enumerator`);
      ++enumValues;
    }
    const key = `${ch.topic}@${h.source}`;
    const s = streams.get(key) ?? { topic: ch.topic, min: seq, max: seq, count: 0n, last: -1n };
    // Echo streams repeat the seq they answer when a wall-clock writer answers one sample twice
    // (joint_io ticking again before the plant's next sample); a repeat counts once.
    const repeat = echoTopics.has(ch.topic) && seq === s.last;
    if (seq <= s.last && !repeat) fail(`${key}: header.seq ${seq} after ${s.last} (file order)`);
    s.last = seq;
    s.min = seq < s.min ? seq : s.min;
    s.max = seq > s.max ? seq : s.max;
    if (!repeat) s.count += 1n;
    streams.set(key, s);
    perTopic[ch.topic] = (perTopic[ch.topic] ?? 0) + 1;
    if (ch.topic === "imp/controller_state") {
      ++controllerStates;
      for (const f of ["t_s", "V", "V_dot", "xi_m", "xi_dot_m_s", "x_m", "x_d_m", "f_e_N", "tau_Nm"]) {
        if (msg[f] === undefined) fail(`ControllerState has no field ${f}`);
        if (!allFinite(msg[f])) fail(`ControllerState.${f} not finite at seq ${seq}`);
      }
    }
  }
  const gaps = {};
  for (const [key, s] of streams) {
    const span = s.max - s.min + 1n;
    const ch = [...channels.values()].find((c) => c.topic === s.topic);
    const reliable = !(ch.metadata.get("recorder_qos") ?? "").startsWith("best_effort");
    if (span !== s.count) {
      gaps[key] = Number(span - s.count);
      if (args.noGaps && reliable) {
        fail(`${key}: ${s.count} messages but header.seq spans ${s.min}..${s.max}`);
      }
    }
  }
  if (messages.length < args.minMessages) {
    fail(`${messages.length} messages, expected at least ${args.minMessages}`);
  }
  // Written once per lockstep step (Diagnostics and ModeCommand are not).
  const perStep = ["imp/joint_state", "imp/joint_command", "imp/wrench", "imp/cartesian_setpoint",
    "imp/controller_state", "sim/plant_joints", "sim/plant_wrench", "sim/actuator_command",
    "sim/plant_truth"];
  for (const topic of args.steps > 0 ? perStep : []) {
    if ((perTopic[topic] ?? 0) < args.steps) {
      fail(`${topic}: ${perTopic[topic] ?? 0} messages, expected one per step (${args.steps})`);
    }
  }
  if (args.topics > 0 && Object.keys(perTopic).length < args.topics) {
    fail(`messages on ${Object.keys(perTopic).length} topics, expected ${args.topics}`);
  }
  console.log(
    JSON.stringify({
      file: args.file,
      messages: messages.length,
      chunks: indexed.chunkIndexes.length,
      compression: indexed.chunkIndexes[0]?.compression ?? "",
      channels: channels.size,
      controller_states: controllerStates,
      per_topic: perTopic,
      gaps,
      lost_samples_metadata: metadata.lost_samples ?? null,
      schema_version: version,
      enum_values_checked: enumValues,
    }),
  );
}

main().catch((e) => fail(e.stack ?? String(e)));
