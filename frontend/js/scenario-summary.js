// The comparison side by side: the live scenario, each pinned one and the measured gait in columns — GVS per
// joint against the human reference and the model's normal gait, sagittal GPS and percentile,
// spatiotemporal parameters, effort per joint with its change from normal — and a phase heat map each.

import { $, capitalise, el, fill, fmt, fmtChange, table } from "./dom.js";
import { renderHeatmap } from "./heatmap.js";

const JOINTS = ["hip", "knee", "ankle"];
const SPATIOTEMPORAL = [
  ["step_time_s", "Step time (s)", 3], ["cadence_steps_per_min", "Cadence (steps/min)", 1],
  ["step_length_m", "Step length (m)", 3], ["speed_m_s", "Speed (m/s)", 2], ["stance_pct", "Stance (% cycle)", 1],
];

/** Rows (label, then one cell per column) of the side-by-side table. Columns: {name, comparison, result}. */
export function summaryRows(columns) {
  const rows = [];
  const row = (label, cell) => rows.push([label, ...columns.map(cell)]);
  for (const joint of JOINTS) row(`${capitalise(joint)} GVS vs human (°)`, (c) => fmt(c.comparison?.reference?.joints?.[joint]?.gvs));
  for (const joint of JOINTS) {
    row(`${capitalise(joint)} GVS vs model normal (°)`, (c) => fmt(c.comparison?.model_normal?.joints?.[joint]?.gvs));
  }
  row("Sagittal GPS (°)", (c) => fmt(c.comparison?.reference?.sagittal_gps));
  row("GPS percentile (adults)", (c) => fmt(c.comparison?.percentile?.percentile, 0));
  for (const [key, label, digits] of SPATIOTEMPORAL) row(label, (c) => fmt(c.result?.spatiotemporal?.[key], digits));
  for (const joint of JOINTS) {
    row(`${capitalise(joint)} ∫|τ|dt (N·m·s), vs normal`, (c) => {
      const windows = c.result?.effort?.[c.result?.cycle?.side]?.[joint];
      return windows ? `${fmt(windows.cycle.abs_impulse_nms)} (${fmtChange(windows.change_from_normal_pct)})` : "–";
    });
  }
  return rows;
}

/** The side-by-side table and heat maps (hidden when the live scenario is alone). */
export function renderComparison(live, pins, measured, heatUnit) {
  const columns = [{ name: "Live", comparison: live.result?.comparison, result: live.result }];
  for (const p of pins) columns.push({ name: `Pinned: ${p.label}`, comparison: p.result?.comparison, result: p.result });
  if (measured?.score) columns.push({ name: `Measured: ${measured.name}`, comparison: measured.score, result: null });
  const node = $("side-by-side");
  node.hidden = columns.length < 2;
  if (node.hidden) return Promise.resolve();
  fill($("side-by-side-table"), table("Scenarios side by side (the plotted leg of each)",
    ["Measure", ...columns.map((c) => c.name)], summaryRows(columns)));
  // one card per column, kept from one redraw to the next: a heat map whose figure is unchanged (a pin's, when
  // the live scenario changes) is then not drawn again (plot-base.draw)
  const holder = $("side-by-side-heatmaps");
  while (holder.children.length > columns.length) holder.lastElementChild.remove();
  return Promise.all(columns.map((c, i) => {
    const id = `heat-scenario-${i}`;
    if (!$(id)) {
      holder.append(el("figure", { class: "card heat-scenario" }, el("figcaption", {}, el("h4", { id: `title-${id}` })),
        el("div", { id, class: "plot plot-heatmap", role: "group", "aria-labelledby": `title-${id}` })));
    }
    $(`title-${id}`).textContent = `${c.name}: deviation per Rancho phase`;
    return renderHeatmap($(id), c.comparison?.reference, heatUnit);
  }));
}
