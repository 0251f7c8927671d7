// A Foxglove client that subscribes to every channel of imp_live and only counts what it gets:
// the load of one Foxglove Studio for the latency figures of tools/live/bench_clients.sh.
// Connects (retrying every 100 ms for up to TIMEOUT_S) and runs until the server closes; prints
// "messages N bytes B".
//
//   node subscribe_all.js ws://127.0.0.1:PORT TIMEOUT_S
"use strict";

const WebSocket = require("ws");
const { FoxgloveClient } = require("@foxglove/ws-protocol");

const [url, timeoutText] = process.argv.slice(2);
const deadline = Date.now() + Number(timeoutText || 60) * 1000;
let messages = 0, bytes = 0, connected = false;

function connect() {
  const client = new FoxgloveClient({ ws: new WebSocket(url, [FoxgloveClient.SUPPORTED_SUBPROTOCOL]) });
  client.on("open", () => { connected = true; });
  client.on("error", () => {});
  client.on("advertise", (channels) => { for (const c of channels) client.subscribe(c.id); });
  client.on("message", ({ data }) => { messages++; bytes += data.byteLength; });
  client.on("close", () => {
    if (connected) {
      console.log(`messages ${messages} bytes ${bytes}`);
      process.exit(0);
    }
    if (Date.now() > deadline) {
      console.error("subscribe_all: could not connect");
      process.exit(1);
    }
    setTimeout(connect, 100);
  });
}
connect();
