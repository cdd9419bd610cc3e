// Running a severity sweep: each severity is one cached POST /api/simulate (so progress is real and a
// point can be opened in the main view at once), a few at a time, reported by the server's own summary
// (the answer's `summary`, the point a sweep reports); then POST /api/sweep, whose points are those same
// cached analyses, gives the walkable threshold, bisected on the server.

import { api } from "./api.js";
import { meta } from "./meta.js";
import { modelBody } from "./model-state.js";
import { simulateBody } from "./state.js";

/** The severities from `from` to `to` by `step` (at most as many as a sweep takes, `to` always included). */
export function severityList(from, to, step) {
  const lo = Math.max(0, Math.min(from, to));
  const hi = Math.max(from, to);
  const inc = step > 0 ? step : hi - lo || 1;
  const values = [];
  for (let s = lo; s < hi - 1e-9 && values.length < meta.max_sweep_severities - 1; s += inc) values.push(+s.toFixed(3));
  values.push(+hi.toFixed(3));
  return [...new Set(values)];
}

/** The body of POST /api/simulate for one severity of the sweep. */
export function pointBody(state, severity) {
  return simulateBody({ ...state, severity, custom: [] });
}

/**
 * Simulate every severity, `concurrency` at a time, reporting each point (the answer's summary) as it arrives.
 * @returns {Promise<object[]>} the points, ascending by severity
 */
export async function runPoints(state, severities, { concurrency = 2, signal, onPoint }) {
  const points = [];
  let next = 0;
  async function worker() {
    while (next < severities.length) {
      const severity = severities[next++];
      const { summary } = await api.simulate(pointBody(state, severity), signal);
      points.push(summary);
      onPoint(summary, points.length, severities.length);
    }
  }
  await Promise.all(Array.from({ length: Math.min(concurrency, severities.length) }, worker));
  return points.sort((a, b) => a.severity_pct - b.severity_pct);
}

/** The server's sweep (POST /api/sweep) of the same severities: its points and the bisected threshold. */
export async function threshold(state, severities, signal) {
  const out = await api.sweep({
    preset: state.preset, side: state.side, severities, gait: { ...state.gait },
    reference: state.reference, hip: state.hip, max_steps: state.maxSteps, ...modelBody(state.model),
  }, signal);
  return { points: out.points, threshold: out.threshold };
}
