// The page state (every input), its URL form and the API request it stands for.
// The URL holds all of it, so a copied link reproduces the exact view.

import { formatModel, modelBody, parseModel } from "./model-state.js";

export const GAIT_FIELDS = [
  // [state key, URL key, label, unit, min, max, step, default]
  ["step_length", "sl", "Step length SL", "m", 0.1, 1.6, 0.01, 0.8],
  ["speed", "vp", "Progression speed Vp", "m/s", 0.2, 3.0, 0.05, 1.4],
  ["clearance", "hm", "Swing-tip clearance Hm", "m", 0.0, 1.0, 0.005, 0.05],
  ["knee_bias", "sigma", "Stance-knee bias σ", "rad", -0.5, 1.0, 0.01, 0.2],
];
export const READINGS = ["foot_separation", "printed"];
export const SIDES = ["right", "left"];
export const JOINTS = ["hip", "knee", "ankle"];
export const ACTIONS = ["extensor", "flexor"];
export const MOD_KINDS = ["strength", "max_torque_nm"];
export const PHASE_TIMINGS = ["standard", "model"];
export const HIP_OPTIONS = ["flexion", "thigh_inclination"];
export const HEAT_UNITS = ["deg", "sd"];

export const DEFAULTS = Object.freeze({
  preset: "normal",
  severity: 100,
  side: "right",
  reference: "fukuchi2018-adults",
  hip: "flexion",
  phases: "standard",
  otherLeg: false,
  showGrf: false, // plot the stance foot's normal reaction
  showTimeline: false, // a failed walk with a cycle: the whole walk on a time axis instead
  gait: Object.freeze(Object.fromEntries(GAIT_FIELDS.map((f) => [f[0], f[7]]).concat([
    ["step_length_reading", "foot_separation"]]))),
  maxSteps: 40,
  custom: Object.freeze([]),
  model: Object.freeze({}), // model assumptions the user changed (model-state.js)
  heatUnit: "deg",
  sweep: Object.freeze({ from: 0, to: 100, step: 10, run: false }),
  projector: false,
});

const MAX_STEPS = [2, 200];
const MAX_CUSTOM = 12;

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
  const kind = parts.slice(3, parts.length - 1).join("_");
  const value = Number(parts[parts.length - 1]);
  const [joint, action, side] = parts;
  if (!JOINTS.includes(joint) || !ACTIONS.includes(action) || !SIDES.includes(side)) return null;
  if (!MOD_KINDS.includes(kind) || !Number.isFinite(value) || value < 0) return null;
  if (kind === "strength" && value > 1) return null;
  return { joint, action, side, kind, value };
}

export function formatModifier(m) {
  return [m.joint, m.action, m.side, m.kind, +Number(m.value).toFixed(4)].join("_");
}

/** The state a query string describes; anything missing or invalid takes its default. */
export function fromSearch(search) {
  const q = new URLSearchParams(search);
  const gait = { ...DEFAULTS.gait };
  for (const [key, urlKey, , , lo, hi] of GAIT_FIELDS) gait[key] = number(q.get(urlKey), lo, hi, gait[key]);
  gait.step_length_reading = oneOf(q.get("reading"), READINGS, gait.step_length_reading);
  return {
    preset: q.get("preset") || DEFAULTS.preset,
    severity: number(q.get("severity"), 0, 1000, DEFAULTS.severity),
    side: oneOf(q.get("side"), SIDES, DEFAULTS.side),
    reference: q.get("ref") || DEFAULTS.reference,
    hip: oneOf(q.get("hip"), HIP_OPTIONS, DEFAULTS.hip),
    phases: oneOf(q.get("phases"), PHASE_TIMINGS, DEFAULTS.phases),
    otherLeg: q.get("other") === "1",
    showGrf: q.get("grf") === "1",
    showTimeline: q.get("tl") === "1",
    gait,
    maxSteps: Math.round(number(q.get("steps"), ...MAX_STEPS, DEFAULTS.maxSteps)),
    custom: q.getAll("mod").map(parseModifier).filter(Boolean).slice(0, MAX_CUSTOM),
    model: parseModel(q),
    heatUnit: oneOf(q.get("heat"), HEAT_UNITS, DEFAULTS.heatUnit),
    sweep: {
      from: number(q.get("sw_from"), 0, 1000, DEFAULTS.sweep.from),
      to: number(q.get("sw_to"), 0, 1000, DEFAULTS.sweep.to),
      step: number(q.get("sw_step"), 0.1, 1000, DEFAULTS.sweep.step),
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
  for (const [key, urlKey] of GAIT_FIELDS) q.set(urlKey, String(state.gait[key]));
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
