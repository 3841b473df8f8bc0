// Checks the 3D scene of a run (/scene/transforms, /scene/entities: the project's
// monitor/scene) against what Foxglove's 3D panel reads and against the run's truth:
//   - every message valid against Foxglove's own published JSON Schema of its type
//     (@foxglove/schemas, validated by ajv) and holding every field that schema declares;
//   - every transform world -> vehicle_<id> equal, number for number, to the truth of that
//     vehicle with the same log time (translation p_W; rotation q_WB as {x, y, z, w});
//   - every vehicle that has transforms drawn (entity vehicle_<id> in its own frame, with
//     rotors) with its reference line (entity vehicle_<id>/reference in the world frame).
// Used by check_mcap.mjs (the recording) and check_foxglove.mjs (live).
import Ajv from "ajv";
import { createRequire } from "node:module";

// A CommonJS folder module, which an ES import cannot name.
const { FrameTransform, SceneUpdate } = createRequire(import.meta.url)("@foxglove/schemas/jsonschema");

const ajv = new Ajv({ strict: false, allErrors: false });
const validators = {
  "foxglove.FrameTransform": ajv.compile(FrameTransform),
  "foxglove.SceneUpdate": ajv.compile(SceneUpdate),
};
const schemas = { "foxglove.FrameTransform": FrameTransform, "foxglove.SceneUpdate": SceneUpdate };

// The first field `schema` declares that `msg` lacks, as a path ("" when none).
function missing(msg, schema, path) {
  if (schema?.type === "object" && schema.properties) {
    if (typeof msg !== "object" || msg === null) return path;
    for (const [k, s] of Object.entries(schema.properties)) {
      if (!(k in msg)) return `${path}.${k}`;
      const m = missing(msg[k], s, `${path}.${k}`);
      if (m) return m;
    }
  } else if (schema?.type === "array" && Array.isArray(msg)) {
    for (const item of msg) {
      const m = missing(item, schema.items, `${path}[]`);
      if (m) return m;
    }
  }
  return "";
}

export class SceneCheck {
  constructor() {
    this.truth = new Map(); // vehicle -> Map(log time -> {p, q})
    this.transforms = []; // [vehicle, log time, transform]
    this.drawn = new Map(); // vehicle -> { body, reference }
    this.counts = { transforms: 0, updates: 0, compared: 0 };
  }

  // A decoded truth of `vehicle` logged at `logTime` (a bigint or number).
  addTruth(vehicle, logTime, msg) {
    if (!this.truth.has(vehicle)) this.truth.set(vehicle, new Map());
    this.truth.get(vehicle).set(BigInt(logTime), { p: Array.from(msg.p_W), q: Array.from(msg.q_WB) });
  }

  // A message of a 3D channel: its schema's name and the parsed JSON. Returns an error or "".
  add(schemaName, logTime, msg) {
    const validate = validators[schemaName];
    if (!validate) return `a 3D message of schema ${schemaName}`;
    if (!validate(msg)) return `${schemaName} invalid against Foxglove's schema: ${ajv.errorsText(validate.errors)}`;
    const lacking = missing(msg, schemas[schemaName], schemaName);
    if (lacking) return `${lacking}: a field of Foxglove's schema missing`;
    if (schemaName === "foxglove.FrameTransform") {
      ++this.counts.transforms;
      const m = /^vehicle_(\d+)$/.exec(msg.child_frame_id);
      if (msg.parent_frame_id !== "world" || !m) return `a transform ${msg.parent_frame_id} -> ${msg.child_frame_id}`;
      const stamp = BigInt(msg.timestamp.sec) * 1000000000n + BigInt(msg.timestamp.nsec);
      if (stamp !== BigInt(logTime)) return `${msg.child_frame_id}: transform stamped ${stamp}, logged at ${logTime}`;
      this.transforms.push([m[1], BigInt(logTime), msg]);
    } else {
      ++this.counts.updates;
      for (const e of msg.entities) {
        const body = /^vehicle_(\d+)$/.exec(e.id), line = /^vehicle_(\d+)\/reference$/.exec(e.id);
        const v = (body ?? line)?.[1];
        if (v === undefined) return `an entity '${e.id}'`;
        const d = this.drawn.get(v) ?? {};
        if (body) {
          if (e.frame_id !== e.id || !e.frame_locked) return `${e.id}: drawn in ${e.frame_id}, frame locked ${e.frame_locked}`;
          if (e.cylinders.length !== 4) return `${e.id}: ${e.cylinders.length} rotors`;
          d.body = e;
        } else {
          if (e.frame_id !== "world" || e.lines.length !== 1 || e.lines[0].points.length < 2) return `${e.id}: not a line in the world frame`;
          d.reference = e;
        }
        this.drawn.set(v, d);
      }
    }
    return "";
  }

  // After every message: an error or "". `minCompared`: transforms that must have met a truth.
  finish(minCompared) {
    for (const [v, stamp, t] of this.transforms) {
      const truth = this.truth.get(v)?.get(stamp);
      if (!truth) continue; // live: a truth before the subscription, or given up
      const { p, q } = truth;
      const got = [t.translation.x, t.translation.y, t.translation.z, t.rotation.w, t.rotation.x, t.rotation.y, t.rotation.z];
      const want = [...p, ...q];
      if (got.some((g, i) => g !== want[i])) return `vehicle_${v} at ${stamp}: transform ${got}, truth ${want}`;
      ++this.counts.compared;
    }
    if (this.counts.compared < minCompared) return `only ${this.counts.compared} transforms met their truth`;
    for (const v of new Set(this.transforms.map(([v]) => v))) {
      const d = this.drawn.get(v);
      if (!d?.body || !d?.reference) return `vehicle_${v}: transforms but no ${d?.body ? "reference line" : "body"} drawn`;
    }
    return "";
  }
}
