// A walk that failed before a full gait cycle: the plotted leg's angles and moments on a time axis up to the
// failure, the steps marked and the moment of failure drawn (result.timeline, see analysis/timeline.py).

import { CYCLE_PLOTS, plotTitle } from "./cycle-plots.js";
import { $, fmt } from "./dom.js";
import { OKABE_ITO, STYLE, plotFontSize } from "./palette.js";
import { cycleLayout, draw, lineTrace } from "./plot-base.js";

/** Shapes and labels: a thin line at each step's start, the failure as a thick dashed line. */
function decorations(timeline) {
  const shapes = [];
  const annotations = [];
  const t = timeline.time_s;
  timeline.step.forEach((k, i) => {
    if (i > 0 && k === timeline.step[i - 1]) return;
    shapes.push({ type: "line", xref: "x", yref: "paper", x0: t[i], x1: t[i], y0: 0, y1: 1, layer: "below",
      line: { color: "#BBBBBB", width: 1 } });
    annotations.push({ xref: "x", yref: "paper", x: t[i], y: 1, xanchor: "left", yanchor: "bottom",
      showarrow: false, text: `step ${k + 1}`, font: { size: plotFontSize() - 2, color: "#333333" },
      name: "step-label" });
  });
  const end = timeline.failure_time_s;
  shapes.push({ type: "line", xref: "x", yref: "paper", x0: end, x1: end, y0: 0, y1: 1,
    line: { color: OKABE_ITO.black, width: 2.5, dash: "dash" } });
  annotations.push({ xref: "x", yref: "paper", x: end, y: 0.02, xanchor: "right", yanchor: "bottom",
    showarrow: false, text: `fails, t = ${fmt(end, 2)} s`, bgcolor: "rgba(255, 255, 255, 0.8)",
    font: { size: plotFontSize() - 1, color: OKABE_ITO.black }, name: "failure" });
  return { shapes, annotations };
}

/** A y range that shows the walk before the failure: values of its last 5 % of time (a divergence can reach
 * 10⁵ N·m there) that leave it are named in a note instead of flattening the rest. */
function readableRange(t, y, end) {
  const before = y.filter((_, i) => t[i] <= 0.95 * end);
  const values = before.length > 2 ? before : y;
  const lo = Math.min(...values);
  const hi = Math.max(...values);
  const pad = 0.1 * (hi - lo || 1);
  const range = [lo - pad, hi + pad];
  const off = y.filter((v) => v < range[0] || v > range[1]);
  const worst = off.length ? off.reduce((a, b) => (Math.abs(b) > Math.abs(a) ? b : a)) : null;
  return { range, note: worst === null ? null : `off the scale at the end: ${fmt(worst, 0)}` };
}

/** Draw the six plots of `result.timeline` for the state's leg. */
export function renderTimelinePlots(result, state, labels) {
  const timeline = result.timeline;
  const deco = decorations(timeline);
  const end = Math.max(timeline.failure_time_s, timeline.time_s.at(-1));
  return Promise.all(CYCLE_PLOTS.map((spec) => {
    $(`title-${spec.id}`).textContent = `${plotTitle(spec, state)} up to the failure`;
    const data = [lineTrace(timeline.time_s, timeline[spec.key], labels.pathological, STYLE.pathological,
      "timeline", "%{y:.1f} at %{x:.2f} s")];
    const { range, note } = readableRange(timeline.time_s, timeline[spec.key], end);
    const annotations = note ? [...deco.annotations, { xref: "paper", yref: "paper", x: 0.98, y: 0.98,
      xanchor: "right", yanchor: "top", showarrow: false, text: note, name: "off-scale",
      font: { size: plotFontSize() - 1 }, bgcolor: "rgba(255, 255, 255, 0.85)" }] : deco.annotations;
    const layout = cycleLayout(spec.yTitle, { shapes: deco.shapes, annotations });
    layout.xaxis = { ...layout.xaxis, title: { text: "time since the walk began (s)" }, range: [0, end * 1.02],
      dtick: null };
    layout.yaxis = { ...layout.yaxis, range };
    return draw($(`plot-${spec.id}`), data, layout, { lazy: true, labels: [] }); // no phases on a time axis
  }));
}
