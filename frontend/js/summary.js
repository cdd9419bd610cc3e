// The summary tables: spatiotemporal parameters, deviation scores (GVS, GPS, percentile) and effort.

import { $, capitalise, el, fill, fmt, fmtChange, table } from "./dom.js";

const SPATIOTEMPORAL = [
  ["step_time_s", "Step time", "s", 3],
  ["stride_time_s", "Stride time", "s", 3],
  ["cadence_steps_per_min", "Cadence", "steps/min", 1],
  ["step_length_m", "Step length", "m", 3],
  ["stride_length_m", "Stride length", "m", 3],
  ["speed_m_s", "Speed", "m/s", 2],
  ["stance_pct", "Stance", "% cycle", 1],
];

function spatiotemporalTable(st) {
  const rows = SPATIOTEMPORAL.map(([key, label, unit, digits]) => [label, fmt(st[key], digits), unit]);
  return table("Spatiotemporal (this leg's last cycle)", ["Parameter", "Value", "Unit"], rows);
}

function scoresTable(comparison) {
  const ref = comparison.reference;
  const normal = comparison.model_normal?.joints || {};
  const rows = Object.entries(ref.joints).map(([joint, v]) => [
    capitalise(joint), fmt(v.gvs), fmt(normal[joint]?.gvs), fmt(v.correlation, 2),
    v.timing_shift_percent === null ? "–" : `${v.timing_shift_percent > 0 ? "+" : ""}${fmt(v.timing_shift_percent, 0)}`,
    fmt(v.within_1sd_percent, 0),
  ]);
  return table("Gait variable scores (angles)",
    ["Joint", "GVS vs human (°)", "GVS vs model normal (°)", "Shape r", "Timing shift (%)", "Within 1 SD (%)"], rows);
}

function gpsBlock(comparison) {
  const gps = comparison.reference.sagittal_gps;
  const p = comparison.percentile;
  const items = [el("p", { class: "big-number", id: "gps" }, el("span", {}, "Sagittal GPS "),
    el("strong", {}, `${fmt(gps)}°`), el("span", { class: "hint" }, ` vs ${comparison.reference.reference.title}`))];
  if (p) {
    const joints = (p.joints || []).join(" + ");
    items.push(el("p", { id: "percentile" },
      `GPS over ${joints}: ${fmt(p.score)}° — percentile ${fmt(p.percentile, 0)} among ${p.n_normal} normal adults `
      + `(their GPS ${fmt(p.normal_mean)} ± ${fmt(p.normal_sd)}°, z = ${fmt(p.z, 1)}).`));
  } else {
    items.push(el("p", { class: "hint" }, "Percentile among normal adults: adults' reference only."));
  }
  return el("div", {}, items);
}

function effortTable(effort, cycleSide) {
  const sides = [cycleSide, cycleSide === "right" ? "left" : "right"];
  const rows = [];
  for (const side of sides) {
    for (const [joint, windows] of Object.entries(effort[side] || {})) {
      const c = windows.cycle;
      rows.push([`${capitalise(side)} ${joint}`, fmt(c.rms_nm), fmt(c.abs_impulse_nms), fmt(c.positive_work_j),
        fmt(c.negative_work_j), fmtChange(windows.change_from_normal_pct)]);
    }
  }
  return table("Control effort over the cycle",
    ["Joint", "RMS torque (N·m)", "∫|τ|dt (N·m·s)", "+Work (J)", "−Work (J)", "∫|τ|dt vs normal"], rows);
}

/** Fill the summary panel from a result (parts without a gait cycle say so). */
export function renderSummary(result) {
  const none = (what) => el("p", { class: "hint" }, `No ${what}: ${result.cycle_note || "no complete gait cycle"}.`);
  fill($("summary-spatiotemporal"), result.spatiotemporal ? spatiotemporalTable(result.spatiotemporal)
    : none("spatiotemporal parameters"));
  fill($("summary-scores"), result.comparison ? [gpsBlock(result.comparison), scoresTable(result.comparison)]
    : none("scores"));
  fill($("summary-effort"), result.effort ? effortTable(result.effort, result.cycle?.side || "right")
    : none("effort"));
}

export function clearSummary(text) {
  for (const id of ["summary-spatiotemporal", "summary-scores", "summary-effort"]) {
    fill($(id), el("p", { class: "hint" }, text));
  }
}
