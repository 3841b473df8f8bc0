// A Foxglove WebSocket client made of Foxglove's own libraries, against a flying run's
// recorder (quad_launch --foxglove PORT): @foxglove/ws-protocol's FoxgloveClient (over the
// `ws` package) connects with the foxglove.websocket.v1 subprotocol, takes serverInfo and every
// channel advertised (also those advertised later), subscribes to all of them, and decodes
// each message: CDR with @foxglove/omgidl-serialization against the schema the channel
// advertised (@foxglove/omgidl-parser reads its IDL), JSON parsed; the 3D scene's messages
// checked as scene_check.mjs does (Foxglove's published schemas; each transform equal to the
// truth of its vehicle received with the same timestamp). With --bad-frames it also
// sends what a broken client would (text that is not JSON, an unknown op, a subscription to a
// channel that does not exist, a binary frame) and expects an error status for each, and on a
// second connection a 100 KiB frame, which the server closes with 1009 (message too big).
//
//   node tests/node/check_foxglove.mjs URL --seconds S --out FILE [--bad-frames]
//
// Writes FILE (JSON): serverInfo, the channels, messages per topic, the decoded truth of
// each vehicle by step ({"0": {"12": [p_x, p_y, p_z], ...}}), the status messages, the time
// frames' count and whether they only went forward. Exit 0 when everything decoded (and the
// bad frames were answered), 1 naming what did not, 2 on bad arguments.
import { parseIDL } from "@foxglove/omgidl-parser";
import { MessageReader } from "@foxglove/omgidl-serialization";
import wsProtocol from "@foxglove/ws-protocol"; // CommonJS: its default export
import { writeFileSync } from "node:fs";
import WebSocket from "ws";
import { SceneCheck } from "./scene_check.mjs";

const { FoxgloveClient } = wsProtocol;

function fail(why) {
  process.stderr.write(`check_foxglove: ${why}\n`);
  process.exit(1);
}

const args = process.argv.slice(2);
let url, seconds = 5, out, badFrames = false;
for (let i = 0; i < args.length; ++i) {
  if (args[i] === "--seconds") seconds = Number(args[++i]);
  else if (args[i] === "--out") out = args[++i];
  else if (args[i] === "--bad-frames") badFrames = true;
  else if (!url && !args[i].startsWith("-")) url = args[i];
  else {
    process.stderr.write(`check_foxglove: unknown argument '${args[i]}'\n`);
    process.exit(2);
  }
}
if (!url || !out || !(seconds > 0)) {
  process.stderr.write("usage: node check_foxglove.mjs URL --seconds S --out FILE [--bad-frames]\n");
  process.exit(2);
}

const ws = new WebSocket(url, [FoxgloveClient.SUPPORTED_SUBPROTOCOL]);
const client = new FoxgloveClient({ ws });
const result = { serverInfo: null, channels: [], messages: {}, truth: {}, statuses: [], time_frames: 0, time_forward: true };
const bySubscription = new Map(); // subscription id -> { channel, reader }
const scene = new SceneCheck();
let lastTime = -1n;

client.on("error", (e) => fail(`connection: ${e.message ?? e}`));
client.on("serverInfo", (info) => { result.serverInfo = info; });
client.on("status", (s) => { result.statuses.push(s); });
client.on("time", ({ timestamp }) => {
  ++result.time_frames;
  if (timestamp < lastTime) result.time_forward = false;
  lastTime = timestamp;
});
client.on("advertise", (channels) => {
  for (const channel of channels) {
    // A JSON Schema's top-level fields (what a plot's message path names).
    const fields = channel.schemaEncoding === "jsonschema" ? Object.keys(JSON.parse(channel.schema).properties ?? {}) : [];
    result.channels.push({ id: channel.id, topic: channel.topic, encoding: channel.encoding, schemaName: channel.schemaName, schemaEncoding: channel.schemaEncoding, fields });
    let reader = null;
    if (channel.encoding === "cdr") {
      if (channel.schemaEncoding !== "omgidl") fail(`${channel.topic}: schema encoding ${channel.schemaEncoding}`);
      try {
        reader = new MessageReader(channel.schemaName, parseIDL(channel.schema));
      } catch (e) {
        fail(`${channel.topic}: its schema does not parse: ${e.message}`);
      }
    } else if (channel.encoding !== "json") {
      fail(`${channel.topic}: encoding ${channel.encoding}`);
    }
    bySubscription.set(client.subscribe(channel.id), { channel, reader });
  }
});
client.on("message", ({ subscriptionId, timestamp, data }) => {
  const sub = bySubscription.get(subscriptionId);
  if (!sub) fail(`a message for subscription ${subscriptionId}, which was never made`);
  const { channel, reader } = sub;
  const bytes = new Uint8Array(data.buffer, data.byteOffset, data.byteLength);
  let msg;
  try {
    msg = reader ? reader.readMessage(bytes) : JSON.parse(new TextDecoder().decode(bytes));
  } catch (e) {
    fail(`${channel.topic}: a message that does not decode: ${e.message}`);
  }
  result.messages[channel.topic] = (result.messages[channel.topic] ?? 0) + 1;
  if (channel.schemaEncoding === "jsonschema" && channel.schemaName.startsWith("foxglove.")) {
    const why = scene.add(channel.schemaName, timestamp, msg);
    if (why) fail(`${channel.topic}: ${why}`);
  }
  const m = /^\/vehicle_(\d+)\/truth$/.exec(channel.topic);
  if (m) {
    scene.addTruth(m[1], timestamp, msg);
    if (String(msg.vehicle_id) !== m[1]) fail(`${channel.topic}: a message of vehicle ${msg.vehicle_id}`);
    (result.truth[m[1]] ??= {})[String(msg.header.step)] = Array.from(msg.p_W);
  }
});
client.on("open", () => {
  if (!badFrames) return;
  ws.send("this is not JSON");
  ws.send(JSON.stringify({ op: "noSuchOp" }));
  ws.send(JSON.stringify({ op: "subscribe", subscriptions: [{ id: 99999, channelId: 65000 }] }));
  ws.send(Buffer.from([0x01, 0, 0, 0, 0]));
  // And on a second connection, a frame over the server's 64 KiB: closed with 1009 (too big).
  const big = new WebSocket(url, [FoxgloveClient.SUPPORTED_SUBPROTOCOL]);
  big.on("open", () => big.send("x".repeat(100 * 1024)));
  big.on("close", (code) => { result.huge_frame_close = code; });
  big.on("error", () => {});
});

await new Promise((resolve) => setTimeout(resolve, seconds * 1000));
client.close();
result.scene_error = scene.finish(20);
result.scene = scene.counts;
writeFileSync(out, JSON.stringify(result, (k, v) => (typeof v === "bigint" ? Number(v) : v), 1));
if (!result.serverInfo) fail("no serverInfo");
if (result.scene_error) fail(`the 3D scene: ${result.scene_error}`);
if (badFrames) {
  const errors = result.statuses.filter((s) => s.level === 2).length;
  if (errors < 4) fail(`${errors} error status(es) for the 4 bad frames: ${JSON.stringify(result.statuses.slice(0, 6))}`);
  if (result.huge_frame_close !== 1009) fail(`a 100 KiB frame: connection closed with ${result.huge_frame_close}, not 1009`);
}
process.stdout.write(JSON.stringify({ channels: result.channels.length, messages: result.messages, time_frames: result.time_frames, scene: result.scene }) + "\n");
process.exit(0);
