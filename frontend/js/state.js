// The page state (every input), its URL form and the API request it stands for.
// The URL holds all of it, so a copied link reproduces the exact view. Ranges, defaults and vocabularies
// come from GET /api/meta (meta.js); only the page's own inputs (phase timing, heat-map unit, sweep) are here.

import { meta, values } from "./meta.js";
import { formatModel, modelBody, parseModel } from "./model-state.js";

/** Short URL keys of the gait fields (a field without one is spelled out). */
const URL_KEYS = { step_length: "sl", speed: "vp", clearance: "hm", knee_bias: "sigma" };
export const PHASE_TIMINGS = ["standard", "model"];
export const HEAT_UNITS = ["deg", "sd"];

/** The gait fields of GET /api/meta with their URL keys. */
export function gaitFields() {
  return meta.gait.map((f) => ({ ...f, urlKey: URL_KEYS[f.name] || f.name }));
}

/** The state of an empty query string: the API's defaults and the page's own. */
export function defaults() {
  return {
    preset: meta.default_preset,
    severity: meta.severity.default,
    side: meta.default_side,
    reference: meta.default_reference,
    hip: meta.default_hip,
    phases: PHASE_TIMINGS[0],
    otherLeg: false,
    showGrf: false, // plot the stance foot's normal reaction
    showTimeline: false, // a failed walk with a cycle: the whole walk on a time axis instead
    gait: { ...Object.fromEntries(meta.gait.map((f) => [f.name, f.default])),
      step_length_reading: meta.default_step_length_reading },
    maxSteps: meta.max_steps.default,
    custom: [],
    model: {}, // model assumptions the user changed (model-state.js)
    heatUnit: HEAT_UNITS[0],
    sweep: { from: meta.severity.min, to: meta.paper_severity_pct, step: 10, run: false },
    projector: false,
  };
}

const within = (field) => [field.min ?? -Infinity, field.max ?? Infinity];

function number(text, lo, hi, fallback) {
  const value = Number(text);
  return text !== null && text !== "" && Number.isFinite(value) && value >= lo && value <= hi ? value : fallback;
}

function oneOf(text, allowed, fallback) {
  return allowed.includes(text) ? text : fallback;
}

/** A custom modifier from its URL form "joint_action_side_kind_value", or null if malformed. */
export function parseModifier(text) {
  const parts = String(text).split("_");
  const kindName = parts.slice(3, parts.length - 1).join("_");
  const value = Number(parts[parts.length - 1]);
  const [joint, action, side] = parts;
  if (!meta.joints.includes(joint) || !meta.actions.includes(action) || !values(meta.sides).includes(side)) return null;
  const kind = meta.modifier_kinds.find((k) => k.name === kindName);
  const [lo, hi] = kind ? within(kind) : [];
  if (!kind || !Number.isFinite(value) || value < lo || value > hi) return null;
  return { joint, action, side, kind: kindName, value };
}

export function formatModifier(m) {
  return [m.joint, m.action, m.side, m.kind, +Number(m.value).toFixed(4)].join("_");
}

/** The state a query string describes; anything missing or invalid takes its default. */
export function fromSearch(search) {
  const q = new URLSearchParams(search);
  const base = defaults();
  const gait = { ...base.gait };
  for (const f of gaitFields()) gait[f.name] = number(q.get(f.urlKey), ...within(f), gait[f.name]);
  gait.step_length_reading = oneOf(q.get("reading"), values(meta.step_length_readings), gait.step_length_reading);
  const severity = within(meta.severity);
  return {
    preset: q.get("preset") || base.preset,
    severity: number(q.get("severity"), ...severity, base.severity),
    side: oneOf(q.get("side"), values(meta.sides), base.side),
    reference: q.get("ref") || base.reference,
    hip: oneOf(q.get("hip"), values(meta.hip_options), base.hip),
    phases: oneOf(q.get("phases"), PHASE_TIMINGS, base.phases),
    otherLeg: q.get("other") === "1",
    showGrf: q.get("grf") === "1",
    showTimeline: q.get("tl") === "1",
    gait,
    maxSteps: Math.round(number(q.get("steps"), ...within(meta.max_steps), base.maxSteps)),
    custom: q.getAll("mod").map(parseModifier).filter(Boolean).slice(0, meta.max_custom),
    model: parseModel(q),
    heatUnit: oneOf(q.get("heat"), HEAT_UNITS, base.heatUnit),
    sweep: {
      from: number(q.get("sw_from"), ...severity, base.sweep.from),
      to: number(q.get("sw_to"), ...severity, base.sweep.to),
      step: number(q.get("sw_step"), 0.1, severity[1], base.sweep.step),
      run: q.get("sweep") === "1",
    },
    projector: q.get("big") === "1",
  };
}

/** The query string of a state (every input, in a fixed order). */
export function toSearch(state) {
  const q = new URLSearchParams();
  q.set("preset", state.preset);
  q.set("severity", String(state.severity));
  q.set("side", state.side);
  q.set("ref", state.reference);
  q.set("hip", state.hip);
  q.set("phases", state.phases);
  if (state.otherLeg) q.set("other", "1");
  if (state.showGrf) q.set("grf", "1");
  if (state.showTimeline) q.set("tl", "1");
  for (const f of gaitFields()) q.set(f.urlKey, String(state.gait[f.name]));
  q.set("reading", state.gait.step_length_reading);
  q.set("steps", String(state.maxSteps));
  for (const m of state.custom) q.append("mod", formatModifier(m));
  formatModel(q, state.model);
  q.set("heat", state.heatUnit);
  q.set("sw_from", String(state.sweep.from));
  q.set("sw_to", String(state.sweep.to));
  q.set("sw_step", String(state.sweep.step));
  if (state.sweep.run) q.set("sweep", "1");
  if (state.projector) q.set("big", "1");
  return q.toString();
}

/** The POST /api/simulate body of a state. */
export function simulateBody(state) {
  return {
    gait: { ...state.gait },
    pathology: {
      preset: state.preset,
      severity: state.severity,
      side: state.side,
      custom: state.custom.map((m) => ({ joint: m.joint, action: m.action, side: m.side, [m.kind]: m.value })),
    },
    reference: state.reference,
    hip: state.hip,
    max_steps: state.maxSteps,
    ...modelBody(state.model),
  };
}

/** The model's normal gait under the same gait parameters, reference and leg. */
export function normalBody(state) {
  const body = simulateBody(state);
  body.pathology = { preset: "normal", side: state.side };
  return body;
}

/** Inputs that change the simulation (display-only inputs such as phase timing excluded). */
export function simulationKey(state) {
  return JSON.stringify(simulateBody(state));
}
