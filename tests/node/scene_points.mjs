// The 3D scene of a run.mcap at one moment, as line segments in the world frame, for a
// headless drawing of what Foxglove's 3D panel shows (deploy/foxglove/snapshot.sh draws it
// with gnuplot): every vehicle's latest entities (/scene/entities) and latest transform
// (/scene/transforms) at or before the time, each primitive placed by the transform the way
// the 3D panel places a frame-locked entity (world <- vehicle_<id>: rotation, then
// translation); the hub and arms as their boxes' long axes, each rotor disc as a 24-gon.
//
//   node tests/node/scene_points.mjs FILE --at SECONDS --out DAT
//
// DAT: gnuplot data blocks (x y z; a "NaN NaN NaN" line between segments, which breaks the
// line without making the segments a surface's scans), one index per kind and state:
// 0 reference lines, 1 flying, 2 failsafe, 3 crashed. Exit 1 naming what is missing.
import { McapIndexedReader } from "@mcap/core";
import { loadDecompressHandlers } from "@mcap/support";
import { readFileSync, writeFileSync } from "node:fs";

function fail(why) {
  process.stderr.write(`scene_points: ${why}\n`);
  process.exit(1);
}
const args = process.argv.slice(2);
let file, at, out;
for (let i = 0; i < args.length; ++i) {
  if (args[i] === "--at") at = Number(args[++i]);
  else if (args[i] === "--out") out = args[++i];
  else file = args[i];
}
if (!file || !out || !(at >= 0)) {
  process.stderr.write("usage: node scene_points.mjs FILE --at SECONDS --out DAT\n");
  process.exit(2);
}

const bytes = new Uint8Array(readFileSync(file));
const reader = await McapIndexedReader.Initialize({
  readable: { size: async () => BigInt(bytes.byteLength), read: async (o, l) => bytes.subarray(Number(o), Number(o + l)) },
  decompressHandlers: await loadDecompressHandlers(),
});
const until = reader.statistics.messageStartTime + BigInt(Math.round(at * 1e9));
const entities = new Map(), transforms = new Map(); // id -> latest
for await (const m of reader.readMessages({ topics: ["/scene/entities", "/scene/transforms"], endTime: until })) {
  const j = JSON.parse(new TextDecoder().decode(m.data));
  if (reader.channelsById.get(m.channelId).topic === "/scene/transforms") transforms.set(j.child_frame_id, j);
  else for (const e of j.entities) entities.set(e.id, e);
}
if (transforms.size === 0) fail(`${file}: no /scene/transforms before ${at} s`);

// v rotated by {x, y, z, w}, then moved by t.
const rotate = (q, v) => {
  const u = [q.x, q.y, q.z], w = q.w;
  const cross = (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
  const uv = cross(u, v), uuv = cross(u, uv);
  return v.map((x, i) => x + 2 * w * uv[i] + 2 * uuv[i]);
};
const place = (pose, p) => { // a point of a primitive, in its entity's frame
  const r = rotate(pose.orientation, p);
  return [r[0] + pose.position.x, r[1] + pose.position.y, r[2] + pose.position.z];
};
const blocks = [[], [], [], []];
const segment = (k, points) => blocks[k].push(points.map((p) => p.join(" ")).join("\n"));
for (const [id, e] of [...entities].sort(([a], [b]) => a.localeCompare(b, "en", { numeric: true }))) {
  if (e.frame_id === "world") {
    for (const l of e.lines) segment(0, l.points.map((p) => [p.x, p.y, p.z]));
    continue;
  }
  const tf = transforms.get(e.frame_id);
  if (!tf) continue; // not placed yet
  const world = (p) => {
    const r = rotate(tf.rotation, p);
    return [r[0] + tf.translation.x, r[1] + tf.translation.y, r[2] + tf.translation.z];
  };
  const state = e.metadata.find((kv) => kv.key === "state")?.value;
  const k = state === "crashed" ? 3 : state === "failsafe" ? 2 : 1;
  for (const c of e.cubes) { // the box's long axis
    const h = c.size.x / 2;
    segment(k, [world(place(c.pose, [-h, 0, 0])), world(place(c.pose, [h, 0, 0]))]);
  }
  for (const c of e.cylinders) {
    const r = c.size.x / 2;
    segment(k, Array.from({ length: 25 }, (_, i) => {
      const a = (2 * Math.PI * i) / 24;
      return world(place(c.pose, [r * Math.cos(a), r * Math.sin(a), 0]));
    }));
  }
  if (!id) fail("an entity without an id");
}
writeFileSync(out, blocks.map((b) => (b.length ? b.join("\nNaN NaN NaN\n") : "NaN NaN NaN") + "\n\n\n").join(""));
process.stdout.write(JSON.stringify({ vehicles: transforms.size, entities: entities.size, at }) + "\n");
