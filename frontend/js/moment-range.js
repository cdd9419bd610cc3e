// Readable moments: the moment plots' y axis holds the human band and the bulk of the model's curves, not
// the post-impact spikes (up to hundreds of N·m). Rule: human mean ± 3 SD ∪ the 2nd–98th percentile of every
// model sample drawn (live, normal, pinned, measured), plus 5 % margin; samples beyond it are marked ▲/▼ at
// the edge. "Full range" (one click) lets Plotly fit every sample.

import { $ } from "./dom.js";

export const CLIP_SD = 3;
export const CLIP_PERCENTILES = [2, 98];
const MODEL_METAS = new Set(["pathological", "normal", "other-leg", "pin", "measured"]);

/** The q-th percentile (0–100) of sorted values, linearly interpolated. */
function percentile(sorted, q) {
  const at = (q / 100) * (sorted.length - 1);
  const lo = Math.floor(at);
  return sorted[lo] + (sorted[Math.min(lo + 1, sorted.length - 1)] - sorted[lo]) * (at - lo);
}

/** [low, high] of the rule above for a plot's traces (null when there is nothing to bound). */
export function clipRange(data) {
  const mean = data.find((t) => t.meta === "reference-mean")?.y || [];
  const upper = data.find((t) => t.meta === "band")?.y || [];
  const edges = [];
  mean.forEach((m, i) => {
    if (m === null || upper[i] === null || upper[i] === undefined) return;
    const sd = upper[i] - m;
    edges.push(m - CLIP_SD * sd, m + CLIP_SD * sd);
  });
  const model = data.filter((t) => MODEL_METAS.has(t.meta)).flatMap((t) => t.y.filter((v) => Number.isFinite(v)))
    .sort((a, b) => a - b);
  if (model.length) edges.push(...CLIP_PERCENTILES.map((q) => percentile(model, q)));
  if (!edges.length) return null;
  const lo = Math.min(...edges);
  const hi = Math.max(...edges);
  const pad = 0.05 * (hi - lo || 1);
  return [lo - pad, hi + pad];
}

export class MomentRange {
  /** @param {() => void} onChange  the toggle changed (redraw) */
  constructor(onChange) {
    this.full = false;
    $("moment-range").addEventListener("click", () => {
      this.full = !this.full;
      $("moment-range").setAttribute("aria-pressed", String(this.full));
      $("moment-range").textContent = this.full ? "Readable range" : "Full range";
      onChange();
    });
  }

  /** Clip a moment plot's y axis and mark the clipped samples (decorator of cycle-plots.js; runs last). */
  decorate(spec, data, layout) {
    if (spec.quantity !== "moment" || this.full) return;
    const range = clipRange(data);
    if (!range) return;
    layout.yaxis = { ...layout.yaxis, range, autorange: false };
    const marks = [];
    for (const trace of data.filter((t) => MODEL_METAS.has(t.meta))) {
      const x = [];
      const y = [];
      const symbol = [];
      trace.y.forEach((v, i) => {
        if (!Number.isFinite(v) || (v >= range[0] && v <= range[1])) return;
        x.push(trace.x[i]);
        y.push(v > range[1] ? range[1] : range[0]);
        symbol.push(v > range[1] ? "triangle-up" : "triangle-down");
      });
      if (x.length) {
        marks.push({ x, y, type: "scatter", mode: "markers", meta: "clipped", name: `${trace.name}: clipped`,
          marker: { color: trace.line.color, size: 7, symbol }, cliponaxis: false,
          hovertemplate: `${trace.name}: beyond the axis (Full range shows it)<extra></extra>` });
      }
    }
    data.push(...marks);
  }
}
