// imp_live's page: subscribes to JointState, ControllerState and Diagnostics over
// foxglove.websocket.v1 and draws the arm (forward kinematics of eqs. 27-28 with the link
// lengths of serverInfo's metadata), the wall, ξ(t), f_e(t), τ(t) and each process's mode and
// deadline-miss counters.
"use strict";

const WINDOW_S = 10;  // seconds of curves shown
const MODES = ["starting", "ready", "running", "safe_stop", "fault"];
const WANTED = ["imp/joint_state", "imp/controller_state", "imp/diagnostics"];

const state = {
  geometry: { l1: 0.45, l2: 0.68, wallPoint: [0.98, 0], wallNormal: [1, 0] },
  joint: null,
  controller: null,
  history: [],  // {t, xi: [2], fe: [2], tau: [2]}
  processes: {},
  received: 0,
  statusText: "",
  drawnT: null,  // JointState t_s of the last frame drawn (the screenshot test waits on it)
};

function connect() {
  const ws = new WebSocket(`ws://${location.host}/`, ["foxglove.websocket.v1"]);
  ws.binaryType = "arraybuffer";
  const channels = {};       // subscription id (= channel id) -> {topic, schemaName, types}
  const schemas = {};        // schema text -> parsed types
  ws.onopen = () => setStatus("connected");
  ws.onclose = () => { setStatus("disconnected; retrying"); setTimeout(connect, 1000); };
  ws.onmessage = (event) => {
    if (typeof event.data === "string") {
      const msg = JSON.parse(event.data);
      if (msg.op === "serverInfo") readGeometry(msg.metadata || {});
      if (msg.op === "status") state.statusText = msg.message;
      if (msg.op === "advertise") {
        const subscriptions = [];
        for (const c of msg.channels) {
          if (!WANTED.includes(c.topic) || c.encoding !== "cdr") continue;
          schemas[c.schema] = schemas[c.schema] || parseIdl(c.schema);
          channels[c.id] = { topic: c.topic, schemaName: c.schemaName, types: schemas[c.schema] };
          subscriptions.push({ id: c.id, channelId: c.id });
        }
        ws.send(JSON.stringify({ op: "subscribe", subscriptions }));
      }
      return;
    }
    const view = new DataView(event.data);
    if (view.getUint8(0) !== 0x01) return;
    const channel = channels[view.getUint32(1, true)];
    if (!channel) return;
    const sample = decodeCdr(channel.types, channel.schemaName, new Uint8Array(event.data, 13));
    state.received++;
    onSample(channel.topic, sample);
  };
}

function readGeometry(m) {
  const pair = (s, d) => (s ? s.split(",").map(Number) : d);
  const g = state.geometry;
  g.l1 = Number(m.l1_m || g.l1);
  g.l2 = Number(m.l2_m || g.l2);
  g.wallPoint = pair(m.wall_point_m, g.wallPoint);
  g.wallNormal = pair(m.wall_normal, g.wallNormal);
}

// idl_cdr.js decodes an enum to its enumerator ("MODE_SAFE_STOP"); shown as "safe_stop".
function modeName(m) {
  if (typeof m === "number") return MODES[m] || String(m);
  return String(m).replace(/^MODE_/, "").toLowerCase();
}

function onSample(topic, s) {
  if (topic === "imp/joint_state") state.joint = s;
  if (topic === "imp/diagnostics") state.processes[s.component] = s;
  if (topic === "imp/controller_state") {
    state.controller = s;
    const h = state.history;
    if (h.length && s.t_s < h[h.length - 1].t) h.length = 0;  // a new run started
    h.push({ t: s.t_s, xi: s.xi_m, fe: s.f_e_N, tau: s.tau_Nm });
    while (h.length && h[0].t < s.t_s - WINDOW_S) h.shift();
  }
}

function setStatus(text) { state.connection = text; }

function drawArm() {
  const canvas = document.getElementById("arm");
  const ctx = canvas.getContext("2d");
  const g = state.geometry;
  const reach = g.l1 + g.l2;
  const scale = canvas.width / (2.4 * reach);
  const X = (x) => canvas.width / 2 + x * scale;
  const Y = (y) => canvas.height / 2 - y * scale;
  ctx.clearRect(0, 0, canvas.width, canvas.height);
  // The wall: the line through x_e perpendicular to its normal, hatched on the far side.
  const [px, py] = g.wallPoint, [nx, ny] = g.wallNormal;
  ctx.strokeStyle = "#8b5a2b";
  ctx.lineWidth = 3;
  ctx.beginPath();
  ctx.moveTo(X(px - ny * 2 * reach), Y(py + nx * 2 * reach));
  ctx.lineTo(X(px + ny * 2 * reach), Y(py - nx * 2 * reach));
  ctx.stroke();
  ctx.lineWidth = 1;
  for (let k = -20; k <= 20; k++) {
    const bx = px - ny * k * 0.1, by = py + nx * k * 0.1;
    ctx.beginPath();
    ctx.moveTo(X(bx), Y(by));
    ctx.lineTo(X(bx + nx * 0.05 - ny * 0.05), Y(by + ny * 0.05 + nx * 0.05));
    ctx.stroke();
  }
  const js = state.joint;
  if (!js) return;
  const [q1, q2] = js.q_rad;
  const elbow = [g.l1 * Math.sin(q1), -g.l1 * Math.cos(q1)];             // (27), (28)
  const tip = [elbow[0] + g.l2 * Math.sin(q1 + q2), elbow[1] - g.l2 * Math.cos(q1 + q2)];
  ctx.strokeStyle = "#1f4e99";
  ctx.lineWidth = 8;
  ctx.lineCap = "round";
  ctx.beginPath();
  ctx.moveTo(X(0), Y(0));
  ctx.lineTo(X(elbow[0]), Y(elbow[1]));
  ctx.lineTo(X(tip[0]), Y(tip[1]));
  ctx.stroke();
  ctx.fillStyle = "#222";
  for (const p of [[0, 0], elbow]) {
    ctx.beginPath();
    ctx.arc(X(p[0]), Y(p[1]), 6, 0, 2 * Math.PI);
    ctx.fill();
  }
  const cs = state.controller;
  if (cs) {  // the desired position x_d
    ctx.strokeStyle = "#c00";
    ctx.lineWidth = 2;
    ctx.beginPath();
    ctx.arc(X(cs.x_d_m[0]), Y(cs.x_d_m[1]), 5, 0, 2 * Math.PI);
    ctx.stroke();
  }
  ctx.fillStyle = "#222";
  ctx.font = "12px sans-serif";
  ctx.fillText(`t = ${js.t_s.toFixed(3)} s   q = (${q1.toFixed(3)}, ${q2.toFixed(3)}) rad`, 8, 16);
}

function drawCurves(id, title, unit, pick) {
  const canvas = document.getElementById(id);
  const ctx = canvas.getContext("2d");
  ctx.clearRect(0, 0, canvas.width, canvas.height);
  const h = state.history;
  ctx.fillStyle = "#222";
  ctx.font = "12px sans-serif";
  ctx.fillText(`${title} [${unit}]`, 8, 14);
  if (h.length < 2) return;
  const t1 = h[h.length - 1].t, t0 = Math.max(h[0].t, t1 - WINDOW_S);
  let lo = Infinity, hi = -Infinity;
  for (const p of h) for (const v of pick(p)) { lo = Math.min(lo, v); hi = Math.max(hi, v); }
  if (hi - lo < 1e-9) { hi += 1; lo -= 1; }
  const left = 50, top = 20, w = canvas.width - left - 10, ht = canvas.height - top - 20;
  const X = (t) => left + ((t - t0) / Math.max(t1 - t0, 1e-9)) * w;
  const Y = (v) => top + (1 - (v - lo) / (hi - lo)) * ht;
  ctx.strokeStyle = "#ccc";
  ctx.strokeRect(left, top, w, ht);
  ctx.fillText(hi.toPrecision(3), 2, top + 10);
  ctx.fillText(lo.toPrecision(3), 2, top + ht);
  ctx.fillText(`${t0.toFixed(1)} s`, left, canvas.height - 4);
  ctx.fillText(`${t1.toFixed(1)} s`, left + w - 40, canvas.height - 4);
  ["#1f77b4", "#d62728"].forEach((color, k) => {
    ctx.strokeStyle = color;
    ctx.lineWidth = 1.5;
    ctx.beginPath();
    h.forEach((p, i) => (i ? ctx.lineTo : ctx.moveTo).call(ctx, X(p.t), Y(pick(p)[k])));
    ctx.stroke();
    ctx.fillStyle = color;
    ctx.fillText(k === 0 ? "1" : "2", left + w - 20 + 10 * k, top + 12);
  });
}

function drawTable() {
  const body = document.querySelector("#processes tbody");
  const rows = Object.keys(state.processes).sort().map((name) => {
    const d = state.processes[name];
    const mode = modeName(d.mode);
    const bad = mode === "fault" || mode === "safe_stop" ? ' class="bad"' : "";
    return `<tr><td>${name}</td><td${bad}>${mode}</td><td>${d.deadline_missed}</td>` +
      `<td>${d.overruns}</td><td>${d.latency_p99_us.toFixed(1)}</td></tr>`;
  });
  body.innerHTML = rows.join("");
  const cs = state.controller;
  document.getElementById("law").textContent = cs
    ? `controller: law ${cs.law_name}, mode ${modeName(cs.mode)}, V = ${cs.V.toFixed(3)}` : "";
  document.getElementById("status").textContent =
    `${state.connection || ""}; ${state.received} messages` +
    (state.statusText ? `; server: ${state.statusText}` : "");
}

function frame() {
  drawArm();
  drawCurves("xi", "ξ(t), impedance error", "m", (p) => p.xi);
  drawCurves("fe", "f_e(t), contact force", "N", (p) => p.fe);
  drawCurves("tau", "τ(t), joint torque", "N·m", (p) => p.tau);
  drawTable();
  if (state.joint && state.history.length) state.drawnT = state.joint.t_s;
}

connect();
setInterval(frame, 50);
