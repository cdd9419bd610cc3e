// Joint × Rancho-phase heat map of the mean deviation of the model's angles from the human mean.

import { meta } from "./meta.js";
import { DIVERGING, plotFontSize } from "./palette.js";
import { TICK_LABELS, draw, noteAnnotation } from "./plot-base.js";

const phaseNames = () => meta.phases.map((p) => p.name);

const UNITS = { deg: ["mean_deviation", "°"], sd: ["mean_deviation_sd", " SD"] };

/** z (joints × phases) of a comparison in the chosen unit. */
export function deviationMatrix(comparison, unit) {
  const [key] = UNITS[unit] || UNITS.deg;
  return meta.joints.map((joint) => phaseNames().map((phase) => {
    const value = comparison?.joints?.[joint]?.phases?.[phase]?.[key];
    return value === undefined ? null : value;
  }));
}

/** Draw the heat map of `comparison` (null: a note); `lazy` as plot-base.draw's. */
export function renderHeatmap(node, comparison, unit, { lazy = false } = {}) {
  const [, suffix] = UNITS[unit] || UNITS.deg;
  const size = plotFontSize();
  const phases = phaseNames();
  const layout = {
    margin: { l: 64, r: 20, t: 16, b: 40 },
    font: { family: "system-ui, sans-serif", size },
    xaxis: { side: "bottom", tickvals: phases, ticktext: phases, fixedrange: true, ...TICK_LABELS },
    yaxis: { autorange: "reversed", fixedrange: true, ...TICK_LABELS },
    paper_bgcolor: "#FFFFFF",
    annotations: [],
  };
  if (!comparison) {
    layout.xaxis.visible = false;
    layout.yaxis.visible = false;
    layout.annotations.push(noteAnnotation("no gait cycle to compare"));
    return draw(node, [], layout, { lazy });
  }
  const z = deviationMatrix(comparison, unit);
  const limit = Math.max(1e-9, ...z.flat().filter((v) => v !== null).map(Math.abs));
  const label = (digits) => z.map((row) => row.map((v) =>
    (v === null ? "" : `${v > 0 ? "+" : ""}${v.toFixed(digits)}`)));
  // numbers in the cells where they fit (about 0.6 em per character): one decimal, else whole numbers, else
  // on hover only
  const cell = (node.clientWidth - layout.margin.l - layout.margin.r - 60) / phases.length;
  const fits = (t) => cell > 0.6 * (size - 1) * Math.max(...t.flat().map((x) => x.length)) + 6;
  const text = [label(1), label(0)].find(fits) || null;
  const trace = {
    type: "heatmap", x: phases, y: meta.joints.map((j) => j[0].toUpperCase() + j.slice(1)), z, text,
    texttemplate: text ? "%{text}" : "", textfont: { size: size - 1 }, zmin: -limit, zmax: limit, zmid: 0,
    colorscale: DIVERGING, xgap: 2, ygap: 2, meta: "deviation",
    colorbar: { title: { text: unit === "sd" ? "SD" : "°" }, thickness: 12 },
    customdata: meta.joints.map(() => meta.phases.map((p) => p.long_name)),
    hovertemplate: `%{y}, %{customdata}: %{z:+.1f}${suffix} vs human mean<extra></extra>`,
  };
  return draw(node, [trace], layout, { lazy });
}
