// The atlas' part of the page state (page.state.atlas): its two axes and measure, their URL form, the
// POST /api/atlas body and the main view's state at a cell.
// Axis ranges are the server's (GET /api/atlas/axes); here only the URL is parsed and written.

/** Measures a cell can be coloured by: [column, label]. */
export const ATLAS_MEASURES = [
  ["walking", "walks (1) or not (0)"],
  ["sagittal_gps_deg", "sagittal GPS vs human (°)"],
  ["sagittal_gps_normal_deg", "sagittal GPS vs model normal (°)"],
  ["step_time_s", "step time (s)"],
  ["effort_total_nms", "effort ∫|τ|dt, all joints (N m s)"],
  ["min_normal_force_n", "smallest normal reaction (N)"],
  ["steps", "steps completed"],
];
export const ATLAS_MAX_VALUES = 21;
export const ATLAS_DEFAULTS = Object.freeze({
  x: Object.freeze({ name: "severity", lo: 0, hi: 100, n: 11 }),
  y: Object.freeze({ name: "speed", lo: 1.0, hi: 1.8, n: 5 }),
  measure: "sagittal_gps_deg",
  run: false,
});

/** An axis from its URL form "name:lo:hi:n", or `fallback` if malformed. */
export function parseAxis(text, fallback) {
  const parts = String(text ?? "").split(":");
  if (parts.length !== 4) return fallback;
  const [name, lo, hi, n] = [parts[0], Number(parts[1]), Number(parts[2]), Number(parts[3])];
  const ok = /^[a-z_]+$/.test(name) && Number.isFinite(lo) && Number.isFinite(hi) && lo < hi
    && Number.isInteger(n) && n >= 2 && n <= ATLAS_MAX_VALUES;
  return ok ? { name, lo, hi, n } : fallback;
}

export const formatAxis = (a) => `${a.name}:${+a.lo.toFixed(6)}:${+a.hi.toFixed(6)}:${a.n}`;

/** The atlas state a query string describes (the page's other inputs are state.js's). */
export function atlasFromSearch(search) {
  const q = new URLSearchParams(search);
  const measure = q.get("at_m");
  return {
    x: parseAxis(q.get("at_x"), ATLAS_DEFAULTS.x),
    y: parseAxis(q.get("at_y"), ATLAS_DEFAULTS.y),
    measure: ATLAS_MEASURES.some(([key]) => key === measure) ? measure : ATLAS_DEFAULTS.measure,
    run: q.get("atlas") === "1",
  };
}

/** A query string (state.js's) with the atlas state added. */
export function withAtlas(search, atlas) {
  if (!atlas) return search;  // before the atlas view has read the URL
  const q = new URLSearchParams(search);
  q.set("at_x", formatAxis(atlas.x));
  q.set("at_y", formatAxis(atlas.y));
  q.set("at_m", atlas.measure);
  if (atlas.run) q.set("atlas", "1");
  return q.toString();
}

/** The POST /api/atlas body from a POST /api/simulate body (its custom modifiers are not mapped; its model
 * assumptions are) and the axes. */
export function atlasBody(simulate, atlas) {
  const { gait, pathology, reference, hip, max_steps, model } = simulate;
  return { preset: pathology.preset, severity: pathology.severity, side: pathology.side, gait, reference, hip,
    max_steps, ...(model ? { model } : {}), x: { ...atlas.x }, y: { ...atlas.y } };
}

/** The page state with one atlas cell's values set (null if an axis is not an input of the main view). */
export function stateAtCell(state, values) {
  const next = { ...state, gait: { ...state.gait }, model: { ...state.model }, custom: [] };
  for (const [name, value] of Object.entries(values)) {
    if (name === "severity") next.severity = value;
    else if (name in next.gait && name !== "step_length_reading") next.gait[name] = value;
    else if (name === "lam") next.model.lam = Array(4).fill(value); // an atlas' Λ is λ1 = … = λ4
    else if (name === "k") next.model.k = value;
    else return null;
  }
  return next;
}
