// The contact block of a result in words, and the stance foot's normal reaction over the walk.
// A result without a contact block (an older server) shows neither sentence nor violation marks.

import { fmt } from "./dom.js";
import { OKABE_ITO, STYLE } from "./palette.js";
import { draw, noteAnnotation } from "./plot-base.js";

/** One sentence on unilateral contact (a pinned walk the ground had to hold down, or friction), or null. */
export function contactSentence(result) {
  const c = result.contact;
  if (!c) return null;
  const parts = [];
  if (c.violated && c.model === "pinned") {
    const v = c.first_violation;
    const first = v ? ` (first at step ${v.step}, t = ${fmt(v.time_s, 2)} s)` : "";
    parts.push("The stance foot is pinned: the ground would have had to pull the foot down with up to "
      + `${fmt(Math.abs(c.min_normal_force_n), 0)} N during ${fmt(c.negative_normal_share_pct, 0)} % `
      + `of stance${first}`);
  } else if (!c.violated) {
    parts.push(`Unilateral contact holds: the ground only pushes (at least ${fmt(c.min_normal_force_n, 0)} N)`);
  }
  if (c.friction_above_1_share_pct > 0) {
    parts.push(`friction would need |Fx/Fy| up to ${fmt(c.max_friction_ratio, 1)} (above 1 during `
      + `${fmt(c.friction_above_1_share_pct, 0)} % of stance)`);
  }
  return parts.length ? `${parts.join("; ")}.` : null;
}

/** Draw the normal reaction (N) against time; the pull the ground would need is shaded. */
export function renderGroundReaction(node, result) {
  const g = result?.ground_reaction;
  const layout = {
    margin: { l: 62, r: 16, t: 26, b: 44 },
    font: { family: "system-ui, sans-serif", size: 12 },
    xaxis: { title: { text: "time since the walk began (s)" }, gridcolor: "#E6E6E6", zeroline: false },
    yaxis: { title: { text: "normal reaction (N), up ↑" }, zeroline: true, zerolinecolor: "#555555",
      zerolinewidth: 1.5, gridcolor: "#E6E6E6" },
    legend: { orientation: "h", y: -0.25, yanchor: "top" },
    hovermode: "x unified", paper_bgcolor: "#FFFFFF", plot_bgcolor: "#FFFFFF", shapes: [], annotations: [],
  };
  if (!g) {
    layout.annotations.push(noteAnnotation("nothing simulated"));
    return draw(node, [], layout, { lazy: true });
  }
  const data = [
    { type: "scatter", mode: "lines", x: g.time_s, y: g.normal_n, name: "normal reaction", meta: "normal-force",
      line: { color: STYLE.pathological.color, width: 2 }, hovertemplate: "%{y:.0f} N<extra></extra>" },
    { type: "scatter", mode: "lines", x: g.time_s, y: g.normal_n.map((v) => Math.min(0, v)),
      name: "the ground would have to pull", meta: "pull", fill: "tozeroy", fillcolor: "rgba(213, 94, 0, 0.3)",
      line: { width: 0 }, hoverinfo: "skip" },
  ];
  const end = result.failure?.time_s;
  if (Number.isFinite(end)) {
    layout.shapes.push({ type: "line", xref: "x", yref: "paper", x0: end, x1: end, y0: 0, y1: 1,
      line: { color: OKABE_ITO.black, width: 2, dash: "dash" } });
    layout.annotations.push({ xref: "x", yref: "paper", x: end, y: 1, yanchor: "bottom", xanchor: "right",
      showarrow: false, text: `fails at t = ${fmt(end, 2)} s`, name: "failure" });
  }
  return draw(node, data, layout, { lazy: true });
}
