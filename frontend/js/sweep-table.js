// The sweep's points as a table, one keyboard-operable "Open" button per point (the plots' clicks need a mouse).

import { el, fill, fmt, fmtChange, table } from "./dom.js";

/** Fill `node` with one row per point; `onOpen(point)` opens it. */
export function renderSweepTable(node, points, onOpen) {
  if (!points.length) {
    fill(node);
    return;
  }
  const sorted = [...points].sort((a, b) => a.severity_pct - b.severity_pct);
  const rows = sorted.map((p) => {
    const gvs = p.gvs_normal_deg || {};
    const open = el("button", { type: "button", class: "small",
      "aria-label": `Open severity ${fmt(p.severity_pct, 0)} %`, dataset: { severity: String(p.severity_pct) },
      onclick: () => onOpen(p) }, "Open");
    return [`${fmt(p.severity_pct, 0)} %`, p.walking ? "walks" : `does not walk: ${p.message}`, fmt(p.sagittal_gps_deg),
      fmt(gvs.hip), fmt(gvs.knee), fmt(gvs.ankle), fmtChange(p.effort_change_pct?.total), open];
  });
  fill(node, table("The sweep's points", ["Severity", "Status", "GPS vs humans (°)", "GVS hip vs normal (°)",
    "GVS knee (°)", "GVS ankle (°)", "∫|τ|dt vs normal", ""], rows, 2));
}
