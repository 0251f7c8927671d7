// Loads imp_live's page (retrying until imp_live listens) in headless Chromium (Debian's `chromium`) through the DevTools
// protocol and takes two screenshots, the second once the page has shown at least GAP_S more
// seconds of the run (JointState t_s); writes A.png, B.png and regions.json (the page
// coordinates of the arm and curve canvases) into OUT_DIR for the pixel comparison.
//
//   node screenshots.js CHROMIUM http://127.0.0.1:PORT/ OUT_DIR GAP_S TIMEOUT_S
"use strict";

const { spawn } = require("child_process");
const fs = require("fs");
const path = require("path");
const WebSocket = require("ws");

const [chromium, url, outDir, gapText, timeoutText] = process.argv.slice(2);
const gap = Number(gapText || 1);
const deadline = Date.now() + Number(timeoutText || 30) * 1000;

function fail(why) {
  console.error(`screenshots: FAIL: ${why}`);
  process.exit(1);
}

const profile = path.join(outDir, "chromium-profile");  // the caller removes OUT_DIR
const browser = spawn(chromium, [
  "--headless=new", "--no-sandbox", "--disable-gpu", "--no-first-run", "--disable-extensions",
  "--disable-background-networking", "--disable-component-update", "--disable-sync",
  "--disable-dev-shm-usage", "--mute-audio", "--remote-debugging-port=0", `--user-data-dir=${profile}`, "--window-size=1200,1100",
  "about:blank",
], { stdio: ["ignore", "ignore", "pipe"] });
let browserLog = "";
browser.stderr.on("data", (d) => { browserLog += d; });
process.on("exit", () => browser.kill("SIGKILL"));

/** Chromium writes its DevTools port into the profile once it listens. */
async function devToolsPort() {
  const file = path.join(profile, "DevToolsActivePort");
  for (;;) {
    if (fs.existsSync(file)) {
      const lines = fs.readFileSync(file, "utf8").split("\n");
      if (lines.length >= 2 && lines[0]) return Number(lines[0]);
    }
    if (browser.exitCode !== null) fail(`chromium exited: ${browserLog.slice(-2000)}`);
    if (Date.now() > deadline) fail("chromium did not open its DevTools port");
    await new Promise((r) => setTimeout(r, 50));  // poll the file at 20 Hz
  }
}

const began = Date.now();
const note = (what) =>
  console.log(`screenshots: ${((Date.now() - began) / 1000).toFixed(2)} s: ${what}`);

async function main() {
  const port = await devToolsPort();
  note("chromium listens");  // the test starts the system once it reads this
  const targets = await (await fetch(`http://127.0.0.1:${port}/json/list`)).json();
  const page = targets.find((t) => t.type === "page");
  if (!page) fail("no page target");
  const ws = new WebSocket(page.webSocketDebuggerUrl);
  await new Promise((resolve, reject) => { ws.on("open", resolve); ws.on("error", reject); });
  let next = 1;
  const waiting = new Map();
  ws.on("message", (text) => {
    const msg = JSON.parse(text);
    if (msg.id && waiting.has(msg.id)) {
      waiting.get(msg.id)(msg);
      waiting.delete(msg.id);
    }
  });
  const call = (method, params = {}) => new Promise((resolve) => {
    const id = next++;
    waiting.set(id, (msg) => {
      if (msg.error) fail(`${method}: ${JSON.stringify(msg.error)}`);
      resolve(msg.result);
    });
    ws.send(JSON.stringify({ id, method, params }));
  });
  const evaluate = async (expression) =>
    (await call("Runtime.evaluate", { expression, returnByValue: true })).result.value;
  /** Waits until `expression` is true in the page (checked every 100 ms). */
  const until = async (expression, what) => {
    for (;;) {
      if (await evaluate(expression)) return;
      if (Date.now() > deadline) {
        fail(`${what}; page ${await evaluate("location.href")}: ${await evaluate("document.getElementById('status')?.textContent")}`);
      }
      await new Promise((r) => setTimeout(r, 100));
    }
  };
  const shot = async (name) => {
    const { data } = await call("Page.captureScreenshot", { format: "png" });
    fs.writeFileSync(path.join(outDir, name), Buffer.from(data, "base64"));
  };
  await call("Page.enable");
  await call("Runtime.enable");
  // imp_live may not listen yet: load the page again (300 ms after each refusal) until its
  // script runs.
  for (;;) {
    await call("Page.navigate", { url });
    await until("document.readyState === 'complete'", "the page did not finish loading");
    if (await evaluate("typeof state !== 'undefined'")) break;
    if (Date.now() > deadline) fail(`the page did not load from ${url}`);
    await new Promise((r) => setTimeout(r, 300));
  }
  note("page loaded");
  // state.drawnT: the JointState time of the last frame the page drew.
  await until("typeof state !== 'undefined' && state.drawnT !== null && state.history.length > 10",
              "the page shows no JointState and ControllerState");
  const t0 = await evaluate("state.drawnT");
  note(`page shows t = ${t0} s`);
  await shot("A.png");
  await until(`state.drawnT >= ${t0 + gap}`, `the page did not draw ${gap} s past ${t0}`);
  await shot("B.png");
  const regions = await evaluate(`JSON.stringify(Object.fromEntries(["arm", "xi", "fe", "tau"].map(
      (id) => { const r = document.getElementById(id).getBoundingClientRect();
                return [id, [r.left, r.top, r.width, r.height].map(Math.round)]; })))`);
  const scale = await evaluate("window.devicePixelRatio");
  fs.writeFileSync(path.join(outDir, "regions.json"),
                   JSON.stringify({ scale, regions: JSON.parse(regions),
                                    t: [t0, await evaluate("state.drawnT")] }));
  console.log(`screenshots: t = ${t0} s and later, in ${outDir}`);
  process.exit(0);
}

main().catch((e) => fail(e.stack || String(e)));
