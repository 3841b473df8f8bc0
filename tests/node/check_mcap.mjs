// Reads an MCAP file of a run with the ecosystem's own libraries and checks it whole:
//   - @mcap/core's stream reader, every record in file order with its CRCs (each chunk's),
//     to the footer; the Data End's CRC recomputed over every byte before it;
//   - @mcap/core's indexed reader (the footer, the summary and its CRC, the chunk indexes),
//     its statistics against the records counted, and every message read through the index;
//   - every CDR message decoded by @foxglove/omgidl-serialization against its channel's schema
//     (@foxglove/omgidl-parser reads the IDL text), a vehicle channel's messages of its vehicle;
//     every JSON message (the events) parsed.
// With --csv DIR, each vehicle's decoded truth, estimate, setpoint and actuator numbers are
// compared, step by step and exactly, with DIR/vehicle_<id>.csv, and so are the errors on
// /vehicle_<id>/errors (JSON, a step now and then) with the CSV's. With --scene, the 3D scene's
// channels must be there and hold (scene_check.mjs): every message valid against Foxglove's
// published schema, every transform equal to its vehicle's truth of the same log time.
//
//   node tests/node/check_mcap.mjs FILE [--csv DIR] [--topics N] [--scene]
//
// Prints a JSON summary on stdout; exit 0 when every check holds, 1 (with the reason on
// stderr) when one does not, 2 on bad arguments.
import { crc32 } from "@foxglove/crc";
import { parseIDL } from "@foxglove/omgidl-parser";
import { MessageReader } from "@foxglove/omgidl-serialization";
import { McapIndexedReader, McapStreamReader } from "@mcap/core";
import { loadDecompressHandlers } from "@mcap/support";
import { existsSync, readFileSync } from "node:fs";
import path from "node:path";
import { SceneCheck } from "./scene_check.mjs";

function fail(why) {
  process.stderr.write(`check_mcap: ${why}\n`);
  process.exit(1);
}

const args = process.argv.slice(2);
let file, csvDir, topicsPerVehicle, sceneWanted = false;
for (let i = 0; i < args.length; ++i) {
  if (args[i] === "--csv") csvDir = args[++i];
  else if (args[i] === "--scene") sceneWanted = true;
  else if (args[i] === "--topics") topicsPerVehicle = Number(args[++i]);
  else if (!file && !args[i].startsWith("-")) file = args[i];
  else {
    process.stderr.write(`check_mcap: unknown argument '${args[i]}'\n`);
    process.exit(2);
  }
}
if (!file) {
  process.stderr.write("usage: node check_mcap.mjs FILE [--csv DIR] [--topics N] [--scene]\n");
  process.exit(2);
}
if (!existsSync(file)) fail(`${file}: no such file`);
const bytes = new Uint8Array(readFileSync(file));
const decompressHandlers = await loadDecompressHandlers();

// 1. Every record, in order, with the CRCs checked.
const counts = {};
let dataEndCrc, dataEndOffset;
{
  const reader = new McapStreamReader({ validateCrcs: true, decompressHandlers, includeChunks: true });
  reader.append(bytes);
  let record;
  try {
    while ((record = reader.nextRecord()) !== undefined) {
      counts[record.type] = (counts[record.type] ?? 0) + 1;
      if (record.type === "DataEnd") dataEndCrc = record.dataSectionCrc;
    }
  } catch (e) {
    fail(`${file}: stream reader: ${e.message}`);
  }
  if (!reader.done()) fail(`${file}: the stream reader did not reach the footer (a torn file?)`);
}
if (dataEndCrc === undefined) fail(`${file}: no Data End record`);

// 2. Through the index: footer, summary (its CRC), statistics, chunk indexes.
const readable = {
  size: async () => BigInt(bytes.byteLength),
  read: async (offset, length) => bytes.subarray(Number(offset), Number(offset + length)),
};
let indexed;
try {
  indexed = await McapIndexedReader.Initialize({ readable, decompressHandlers });
} catch (e) {
  fail(`${file}: indexed reader: ${e.message}`);
}
// Where the Data End record starts (the indexed reader finds it before the summary).
dataEndOffset = Number(indexed.dataEndOffset);
const recomputed = crc32(bytes.subarray(0, dataEndOffset));
if (dataEndCrc !== 0 && recomputed !== dataEndCrc)
  fail(`${file}: data section CRC ${recomputed}, the Data End says ${dataEndCrc}`);
const stats = indexed.statistics;
if (!stats) fail(`${file}: no Statistics record in the summary`);
const messages = BigInt(counts.Message ?? 0);
if (stats.messageCount !== messages)
  fail(`${file}: statistics count ${stats.messageCount} messages, the file has ${messages}`);
if (stats.chunkCount !== (counts.Chunk ?? 0) || indexed.chunkIndexes.length !== stats.chunkCount)
  fail(`${file}: ${counts.Chunk} chunks, ${indexed.chunkIndexes.length} chunk indexes, statistics ${stats.chunkCount}`);
if (stats.channelCount !== indexed.channelsById.size)
  fail(`${file}: statistics count ${stats.channelCount} channels, the summary has ${indexed.channelsById.size}`);

// 3. Every message through the index, decoded against its schema.
const readers = new Map(); // schema id -> MessageReader
function readerOf(channel) {
  if (!readers.has(channel.schemaId)) {
    const schema = indexed.schemasById.get(channel.schemaId);
    if (!schema) fail(`${file}: channel ${channel.topic} has no schema ${channel.schemaId}`);
    if (schema.encoding !== "omgidl") fail(`${file}: schema ${schema.name} is ${schema.encoding}, not omgidl`);
    readers.set(channel.schemaId, new MessageReader(schema.name, parseIDL(new TextDecoder().decode(schema.data))));
  }
  return readers.get(channel.schemaId);
}
const scene = new SceneCheck();
const errorRows = new Map(); // vehicle -> its /vehicle_<id>/errors messages
const perChannel = new Map();
const decoded = new Map(); // topic -> Map(step -> message)
let lastLogTime = -1n;
for await (const m of indexed.readMessages({ validateCrcs: true })) {
  const channel = indexed.channelsById.get(m.channelId);
  if (m.logTime < lastLogTime) fail(`${channel.topic}: log time ${m.logTime} after ${lastLogTime}: not in order`);
  lastLogTime = m.logTime;
  let msg;
  try {
    if (channel.messageEncoding === "cdr") msg = readerOf(channel).readMessage(m.data);
    else if (channel.messageEncoding === "json") msg = JSON.parse(new TextDecoder().decode(m.data));
    else fail(`${channel.topic}: message encoding ${channel.messageEncoding}`);
  } catch (e) {
    fail(`${channel.topic}, sequence ${m.sequence}: cannot decode: ${e.message}`);
  }
  perChannel.set(m.channelId, (perChannel.get(m.channelId) ?? 0n) + 1n);
  const schema = indexed.schemasById.get(channel.schemaId);
  const errorsOf = /^\/vehicle_(\d+)\/errors$/.exec(channel.topic);
  if (errorsOf) {
    if (String(msg.vehicle_id) !== errorsOf[1]) fail(`${channel.topic}: errors of vehicle ${msg.vehicle_id}`);
    if (!errorRows.has(errorsOf[1])) errorRows.set(errorsOf[1], []);
    errorRows.get(errorsOf[1]).push(msg);
    continue;
  }
  if (schema?.encoding === "jsonschema") {
    const why = scene.add(schema.name, m.logTime, msg);
    if (why) fail(`${channel.topic}, sequence ${m.sequence}: ${why}`);
  }
  const vehicle = channel.metadata.get("vehicle_id");
  if (vehicle === undefined) continue;
  if (String(msg.vehicle_id) !== vehicle) fail(`${channel.topic}: a message of vehicle ${msg.vehicle_id}`);
  if (!decoded.has(channel.topic)) decoded.set(channel.topic, new Map());
  decoded.get(channel.topic).set(Number(msg.header.step), msg);
  if (channel.topic.endsWith("/truth")) scene.addTruth(vehicle, m.logTime, msg);
}
{
  const why = scene.finish(sceneWanted ? 1 : 0);
  if (why) fail(`the 3D scene: ${why}`);
  if (sceneWanted && scene.counts.compared !== scene.counts.transforms)
    fail(`the 3D scene: ${scene.counts.transforms} transforms, ${scene.counts.compared} with a truth of their log time`);
}
for (const [id, n] of stats.channelMessageCounts)
  if ((perChannel.get(id) ?? 0n) !== n)
    fail(`channel ${indexed.channelsById.get(id)?.topic}: statistics ${n} messages, the index gave ${perChannel.get(id) ?? 0n}`);
const vehicles = new Set([...indexed.channelsById.values()].map((c) => c.metadata.get("vehicle_id")).filter((v) => v !== undefined));
if (topicsPerVehicle !== undefined)
  for (const v of vehicles) {
    const n = [...indexed.channelsById.values()].filter((c) => c.metadata.get("vehicle_id") === v).length;
    if (n !== topicsPerVehicle) fail(`vehicle ${v}: ${n} channels, expected ${topicsPerVehicle}`);
  }

// 4. The numbers against the CSVs.
let compared = 0, comparedErrors = 0;
if (csvDir) {
  const columns = {
    truth: [["p_W", ["p_x", "p_y", "p_z"]], ["v_W", ["v_x", "v_y", "v_z"]],
            ["q_WB", ["q_eta", "q_x", "q_y", "q_z"]], ["w_B", ["w_x", "w_y", "w_z"]],
            ["rotor_speeds", ["omega_1", "omega_2", "omega_3", "omega_4"]],
            ["applied_wrench", ["applied_thrust", "applied_tau_x", "applied_tau_y", "applied_tau_z"]],
            ["wind_W", ["wind_x", "wind_y", "wind_z"]]],
    estimate: [["p_hat_W", ["p_hat_x", "p_hat_y", "p_hat_z"]], ["v_hat_W", ["v_hat_x", "v_hat_y", "v_hat_z"]]],
    // The CSV's thrust is the position loop's T of the step (its setpoint's); in real time the
    // actuator command of a step carries the newest setpoint's T, the previous step's.
    attitude_setpoint: [["q_d", ["qd_eta", "qd_x", "qd_y", "qd_z"]], ["p_d_W", ["pd_x", "pd_y", "pd_z"]],
                        ["thrust", ["thrust"]]],
    actuator: [["tau_B", ["tau_x", "tau_y", "tau_z"]],
               ["theta_hat", ["theta_hat_1", "theta_hat_2", "theta_hat_3"]]],
  };
  for (const v of vehicles) {
    const csv = path.join(csvDir, `vehicle_${v}.csv`);
    if (!existsSync(csv)) fail(`${csv}: no such file for vehicle ${v} of the MCAP`);
    const lines = readFileSync(csv, "utf8").trim().split("\n");
    const rowsByStep = new Map();
    const head = lines[0].split(",");
    const col = Object.fromEntries(head.map((c, i) => [c, i]));
    for (const line of lines.slice(1)) {
      const row = line.split(",");
      const step = Number(row[col.step]);
      rowsByStep.set(step, row);
      for (const [topic, fields] of Object.entries(columns)) {
        const msg = decoded.get(`/vehicle_${v}/${topic}`)?.get(step);
        if (!msg) fail(`/vehicle_${v}/${topic}: no message of step ${step} (in ${csv})`);
        for (const [field, names] of fields) {
          const values = Array.isArray(msg[field]) || ArrayBuffer.isView(msg[field]) ? msg[field] : [msg[field]];
          names.forEach((name, i) => {
            const expected = Number(row[col[name]]);
            if (values[i] !== expected && !(Number.isNaN(values[i]) && Number.isNaN(expected)))
              fail(`/vehicle_${v}/${topic} step ${step}: ${field}[${i}] = ${values[i]}, ${csv} ${name} = ${expected}`);
            ++compared;
          });
        }
      }
    }
    for (const e of errorRows.get(v) ?? []) {
      const row = rowsByStep.get(Number(e.step));
      if (!row) fail(`/vehicle_${v}/errors: step ${e.step}, which ${csv} does not have`);
      for (const name of ["err_p", "err_p_obs", "err_v_obs", "dq_eps"]) {
        if (e[name] !== Number(row[col[name]]))
          fail(`/vehicle_${v}/errors step ${e.step}: ${name} = ${e[name]}, ${csv} ${name} = ${row[col[name]]}`);
        ++comparedErrors;
      }
    }
  }
}

process.stdout.write(JSON.stringify({
  file, records: counts, messages: Number(messages), chunks: stats.chunkCount,
  channels: indexed.channelsById.size, schemas: indexed.schemasById.size,
  vehicles: vehicles.size, decoded: [...perChannel.values()].reduce((a, b) => a + Number(b), 0),
  compared_numbers: compared, compared_errors: comparedErrors, data_section_crc: dataEndCrc,
  scene: scene.counts,
  topics: Object.fromEntries([...perChannel].map(([id, n]) => [indexed.channelsById.get(id).topic, Number(n)])), compressions: [...new Set(indexed.chunkIndexes.map((c) => c.compression))],
}) + "\n");
