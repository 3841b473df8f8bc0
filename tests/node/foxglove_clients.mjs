// Foxglove clients that misbehave, against a flying run's recorder (quad_launch --foxglove):
//   stall URL --seconds S   one client that subscribes to every channel advertised and then
//                           never reads (its socket paused) for S seconds, then closes;
//   churn URL --count N     N clients one after another, each taking serverInfo and the
//                           channels, subscribing to every one and dropping its connection
//                           without a close handshake (the socket destroyed);
//   read URL --count N --seconds S
//                           N clients at once, each subscribed to every channel (also those
//                           advertised later) and reading for S seconds: the messages and
//                           bytes each got (deploy/bench_foxglove.py).
// Foxglove's own FoxgloveClient (@foxglove/ws-protocol) over `ws` makes each connection.
// Prints a JSON line (what was done); exit 0 when it was, 1 naming what failed, 2 on bad
// arguments.
import wsProtocol from "@foxglove/ws-protocol"; // CommonJS: its default export
import WebSocket from "ws";

const { FoxgloveClient } = wsProtocol;

function fail(why) {
  process.stderr.write(`foxglove_clients: ${why}\n`);
  process.exit(1);
}

const [mode, url, ...rest] = process.argv.slice(2);
let seconds = 5, count = 100;
for (let i = 0; i < rest.length; ++i) {
  if (rest[i] === "--seconds") seconds = Number(rest[++i]);
  else if (rest[i] === "--count") count = Number(rest[++i]);
  else {
    process.stderr.write(`foxglove_clients: unknown argument '${rest[i]}'\n`);
    process.exit(2);
  }
}
if (!["stall", "churn", "read"].includes(mode) || !url || !(seconds > 0) || !(count > 0)) {
  process.stderr.write("usage: node foxglove_clients.mjs stall|churn|read URL [--seconds S] [--count N]\n");
  process.exit(2);
}

// A client subscribed to every channel of the first advertise; resolves with it and its
// socket once it has both serverInfo and that advertise.
function connect() {
  return new Promise((resolve, reject) => {
    const ws = new WebSocket(url, [FoxgloveClient.SUPPORTED_SUBPROTOCOL]);
    const client = new FoxgloveClient({ ws });
    let info = false;
    const timer = setTimeout(() => reject(new Error("no serverInfo and advertise within 10 s")), 10000);
    client.on("error", (e) => reject(new Error(`connection: ${e.message ?? e}`)));
    client.on("serverInfo", () => { info = true; });
    const got = { messages: 0, bytes: 0 };
    client.on("message", ({ data }) => {
      ++got.messages;
      got.bytes += data.byteLength;
    });
    client.on("advertise", (channels) => {
      for (const c of channels) client.subscribe(c.id);
      if (!info) return;
      clearTimeout(timer);
      resolve({ client, ws, channels: channels.length, got });
    });
  });
}

if (mode === "stall") {
  const { client, ws, channels } = await connect().catch((e) => fail(e.message));
  ws._socket.pause(); // the TCP socket read no more: the server's queue for it fills
  await new Promise((r) => setTimeout(r, seconds * 1000));
  ws._socket.resume();
  client.close();
  process.stdout.write(JSON.stringify({ mode, channels, seconds }) + "\n");
} else if (mode === "read") {
  const clients = await Promise.all(Array.from({ length: count }, connect)).catch((e) => fail(e.message));
  await new Promise((r) => setTimeout(r, seconds * 1000));
  for (const c of clients) c.client.close();
  const messages = clients.map((c) => c.got.messages), bytes = clients.map((c) => c.got.bytes);
  process.stdout.write(JSON.stringify({ mode, clients: count, seconds, messages, bytes }) + "\n");
} else {
  let subscribed = 0;
  for (let i = 0; i < count; ++i) {
    const { ws, channels } = await connect().catch((e) => fail(`client ${i + 1}: ${e.message}`));
    subscribed += channels;
    ws._socket.destroy(); // gone without a close frame
  }
  process.stdout.write(JSON.stringify({ mode, clients: count, subscriptions: subscribed }) + "\n");
}
process.exit(0);
