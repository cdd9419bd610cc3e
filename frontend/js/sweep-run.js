// Running a severity sweep: each severity is one cached POST /api/simulate (so progress is real and a
// point can be opened in the main view at once), a few at a time; the walkable threshold is bracketed by
// the points, and POST /api/sweep can bisect it on the server.

import { api } from "./api.js";
import { modelBody } from "./model-state.js";
import { simulateBody } from "./state.js";

export const MAX_POINTS = 21;

/** The severities from `from` to `to` by `step` (at most MAX_POINTS, `to` always included). */
export function severityList(from, to, step) {
  const lo = Math.max(0, Math.min(from, to));
  const hi = Math.max(from, to);
  const inc = step > 0 ? step : hi - lo || 1;
  const values = [];
  for (let s = lo; s < hi - 1e-9 && values.length < MAX_POINTS - 1; s += inc) values.push(+s.toFixed(3));
  values.push(+hi.toFixed(3));
  return [...new Set(values)];
}

/** ∫|τ|dt change from the model's normal gait (%) per joint and in total, from a leg's effort windows. */
function effortChange(windows) {
  const out = {};
  let total = 0;
  let normal = 0;
  for (const [joint, w] of Object.entries(windows)) {
    out[joint] = w.change_from_normal_pct;
    if (w.change_from_normal_pct === null) return { ...out, total: null };
    total += w.cycle.abs_impulse_nms;
    normal += w.cycle.abs_impulse_nms / (1 + w.change_from_normal_pct / 100);
  }
  return { ...out, total: normal > 0 ? 100 * (total / normal - 1) : null };
}

/** The sweep summary of one simulation (the fields of the API's sweep points, plus the GVS per joint and
 * the effort change against the model's normal gait). */
export function summarise(result, severity, side) {
  let effort = null;
  if (result.effort?.[side]) {
    effort = Object.fromEntries(Object.entries(result.effort[side]).map(([j, w]) => [j, w.cycle.abs_impulse_nms]));
    effort.total = Object.values(effort).reduce((a, b) => a + b, 0);
  }
  const normal = result.comparison?.model_normal?.joints;
  return {
    gvs_normal_deg: normal ? Object.fromEntries(Object.entries(normal).map(([j, v]) => [j, v.gvs])) : null,
    effort_change_pct: result.effort?.[side] ? effortChange(result.effort[side]) : null,
    severity_pct: severity,
    status: result.status,
    message: result.message,
    walking: String(result.status).startsWith("walking"),
    sagittal_gps_deg: result.comparison?.reference?.sagittal_gps ?? null,
    effort_abs_impulse_nms: effort,
    step_time_s: result.spatiotemporal?.step_time_s ?? null,
  };
}

/** Largest walking severity below the smallest failing one, from the points alone. */
export function bracket(points) {
  const sorted = [...points].sort((a, b) => a.severity_pct - b.severity_pct);
  const failing = sorted.find((p) => !p.walking);
  const failsAt = failing ? failing.severity_pct : null;
  const walking = sorted.filter((p) => p.walking && (failsAt === null || p.severity_pct < failsAt));
  return {
    walkable_up_to_pct: walking.length ? walking[walking.length - 1].severity_pct : null,
    fails_at_pct: failsAt,
    monotone: failsAt === null || !sorted.some((p) => p.walking && p.severity_pct > failsAt),
    bisected: false,
  };
}

/** The body of POST /api/simulate for one severity of the sweep. */
export function pointBody(state, severity) {
  return simulateBody({ ...state, severity, custom: [] });
}

/**
 * Simulate every severity, `concurrency` at a time, reporting each point as it arrives.
 * @returns {Promise<object[]>} the points, ascending by severity
 */
export async function runPoints(state, severities, { concurrency = 2, signal, onPoint }) {
  const points = [];
  let next = 0;
  async function worker() {
    while (next < severities.length) {
      const severity = severities[next++];
      const result = await api.simulate(pointBody(state, severity), signal);
      const point = summarise(result, severity, state.side);
      points.push(point);
      onPoint(point, points.length, severities.length);
    }
  }
  await Promise.all(Array.from({ length: Math.min(concurrency, severities.length) }, worker));
  return points.sort((a, b) => a.severity_pct - b.severity_pct);
}

/** The server's bisection of the walkable threshold (POST /api/sweep) for the same severities. */
export async function bisect(state, severities, signal) {
  const out = await api.sweep({
    preset: state.preset, side: state.side, severities, gait: { ...state.gait },
    reference: state.reference, hip: state.hip, max_steps: state.maxSteps, ...modelBody(state.model),
  }, signal);
  return { points: [...out.points, ...out.threshold.probes], threshold: { ...out.threshold, bisected: true } };
}
