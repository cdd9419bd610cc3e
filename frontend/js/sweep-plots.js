// Plots of a severity sweep: sagittal GPS, GVS against the model's normal gait, control effort and its change
// against severity, the walkable threshold marked.

import { OKABE_ITO, STYLE, plotFontSize } from "./palette.js";
import { draw, noteAnnotation } from "./plot-base.js";

const EFFORT_SERIES = [
  ["total", "Total", OKABE_ITO.black, "solid"],
  ["hip", "Hip", OKABE_ITO.orange, "dash"],
  ["knee", "Knee", OKABE_ITO.skyBlue, "dot"],
  ["ankle", "Ankle", OKABE_ITO.green, "dashdot"],
];

function layout(yTitle, threshold, maxSeverity) {
  const shapes = [];
  const annotations = [];
  const up = threshold?.walkable_up_to_pct;
  const fails = threshold?.fails_at_pct;
  if (Number.isFinite(up) && Number.isFinite(fails)) {
    shapes.push({ type: "rect", xref: "x", yref: "paper", x0: up, x1: fails, y0: 0, y1: 1, layer: "below",
      fillcolor: "rgba(213, 94, 0, 0.12)", line: { width: 0 } });
  }
  if (Number.isFinite(fails)) {
    shapes.push({ type: "rect", xref: "x", yref: "paper", x0: fails, x1: maxSeverity, y0: 0, y1: 1,
      layer: "below", fillcolor: "rgba(0, 0, 0, 0.06)", line: { width: 0 } });
  }
  if (Number.isFinite(up)) {
    shapes.push({ type: "line", xref: "x", yref: "paper", x0: up, x1: up, y0: 0, y1: 1,
      line: { color: OKABE_ITO.vermillion, width: 2, dash: "dash" } });
    annotations.push({ xref: "x", yref: "paper", x: up, y: 1, yanchor: "bottom", showarrow: false,
      text: `walkable up to ${up.toFixed(0)} %`, font: { color: OKABE_ITO.vermillion }, name: "threshold" });
  }
  return {
    margin: { l: 62, r: 16, t: 30, b: 80 },
    font: { family: "system-ui, sans-serif", size: plotFontSize() },
    xaxis: { title: { text: "severity (%)" }, range: [0, maxSeverity], gridcolor: "#E6E6E6" },
    yaxis: { title: { text: yTitle }, rangemode: "tozero", gridcolor: "#E6E6E6" },
    legend: { orientation: "h", y: -0.3, yanchor: "top" },
    hovermode: "closest",
    paper_bgcolor: "#FFFFFF",
    plot_bgcolor: "#FFFFFF",
    shapes, annotations,
  };
}

function failureTrace(points) {
  const failed = points.filter((p) => !p.walking);
  return {
    type: "scatter", mode: "markers", name: "does not walk", meta: "failed",
    x: failed.map((p) => p.severity_pct), y: failed.map(() => 0), text: failed.map((p) => p.message),
    marker: { symbol: "x", size: 11, color: OKABE_ITO.vermillion },
    hovertemplate: "%{x:.0f} %: %{text}<extra></extra>",
  };
}

function walkingXY(points, value) {
  const ok = points.filter((p) => p.walking && value(p) !== null && value(p) !== undefined);
  return { x: ok.map((p) => p.severity_pct), y: ok.map(value) };
}

/** Lines of `value(point)[key]` per series (walking points only). */
function seriesTraces(points, value, metaPrefix, unit, series = EFFORT_SERIES) {
  return series.map(([key, name, color, dash]) => ({
    type: "scatter", mode: "lines+markers", name, meta: `${metaPrefix}-${key}`,
    ...walkingXY(points, (p) => value(p)?.[key] ?? null),
    line: { color, width: key === "total" ? 2.5 : 1.8, dash }, marker: { size: 6, color },
    hovertemplate: `${name}: %{y:.1f}${unit} at %{x:.0f} %<extra></extra>`,
  }));
}

/**
 * The four sweep plots in `nodes` {gps, gvs, effort, change}: GPS against humans (which the model's own
 * normal-gait difference dominates), GVS per joint against the model's normal gait, ∫|τ|dt, and its change
 * from the normal gait; the threshold marked on each.
 */
export function renderSweepPlots(nodes, points, threshold, maxSeverity) {
  const sorted = [...points].sort((a, b) => a.severity_pct - b.severity_pct);
  const layouts = {
    gps: layout("sagittal GPS vs humans (°)", threshold, maxSeverity),
    gvs: layout("GVS vs model normal (°)", threshold, maxSeverity),
    effort: layout("∫|τ|dt over the cycle (N·m·s)", threshold, maxSeverity),
    change: layout("∫|τ|dt vs model normal (%)", threshold, maxSeverity),
  };
  layouts.change.yaxis.rangemode = "normal";
  if (!sorted.length) {
    for (const l of Object.values(layouts)) l.annotations.push(noteAnnotation("run a sweep to fill this plot"));
  }
  const gps = {
    type: "scatter", mode: "lines+markers", name: "sagittal GPS (walking)", meta: "gps",
    ...walkingXY(sorted, (p) => p.sagittal_gps_deg),
    line: { color: STYLE.pathological.color, width: 2.5 }, marker: { size: 8 },
    hovertemplate: "%{x:.0f} %: GPS %{y:.1f}°<extra></extra>",
  };
  const failed = failureTrace(sorted);
  return Promise.all([
    draw(nodes.gps, [gps, failed], layouts.gps),
    draw(nodes.gvs, [...seriesTraces(sorted, (p) => p.gvs_normal_deg, "gvs", "°", EFFORT_SERIES.slice(1)), failed],
      layouts.gvs),
    draw(nodes.effort, [...seriesTraces(sorted, (p) => p.effort_abs_impulse_nms, "effort", " N·m·s"), failed],
      layouts.effort),
    draw(nodes.change, [...seriesTraces(sorted, (p) => p.effort_change_pct, "change", " %"), failed],
      layouts.change),
  ]);
}
