// The six cycle plots (hip, knee, ankle × angle, moment): reference band and mean, the model's normal gait,
// the pathological gait (and optionally the other leg), with the Rancho phases and toe-off lines.

import { $, el } from "./dom.js";
import { STYLE } from "./palette.js";
import { phaseDecorations, phaseList } from "./phases.js";
import { bandTraces, cycleLayout, draw, lineTrace, noteAnnotation } from "./plot-base.js";
import { MODEL_MASS_KG } from "./reference.js";

export const CYCLE_PLOTS = [
  { id: "angle-hip", quantity: "angle", joint: "hip", key: "hip_flexion_deg", title: "Hip flexion",
    yTitle: "flexion (°) ↑" },
  { id: "angle-knee", quantity: "angle", joint: "knee", key: "knee_flexion_deg", title: "Knee flexion",
    yTitle: "flexion (°) ↑" },
  { id: "angle-ankle", quantity: "angle", joint: "ankle", key: "ankle_dorsiflexion_deg",
    title: "Ankle dorsiflexion", yTitle: "dorsiflexion (°) ↑" },
  { id: "moment-hip", quantity: "moment", joint: "hip", key: "hip_moment_nm", title: "Hip moment",
    yTitle: "N·m, extensor ↑" },
  { id: "moment-knee", quantity: "moment", joint: "knee", key: "knee_moment_nm", title: "Knee moment",
    yTitle: "N·m, extensor ↑" },
  { id: "moment-ankle", quantity: "moment", joint: "ankle", key: "ankle_moment_nm", title: "Ankle moment",
    yTitle: "N·m, plantarflexor ↑" },
];

const PERCENT = Array.from({ length: 101 }, (_, i) => i);

const decorators = [];
/** Register {decorate(spec, data, layout, state), legend()} (both optional): run in registration order on
 * each cycle plot before it is drawn, and their legend entries appended (pinned scenarios and the measured
 * gait add traces; the moment range clips the y axis). */
export function addPlotDecorator(decorator) {
  decorators.push(decorator);
}

/** Title of a plot; the hip angle may be thigh inclination (adults' option). */
export function plotTitle(spec, state) {
  return spec.id === "angle-hip" && state.hip === "thigh_inclination" ? "Thigh inclination" : spec.title;
}

/** The figure card of each plot (title, plot node, PNG button) into the two grids. */
export function buildPlotCards(onPNG) {
  for (const spec of CYCLE_PLOTS) {
    const grid = $(spec.quantity === "angle" ? "angle-grid" : "moment-grid");
    const heading = el("h3", { id: `title-${spec.id}` }, spec.title);
    const button = el("button", { type: "button", class: "small", onclick: () => onPNG(spec),
      "aria-label": `Download the ${spec.title.toLowerCase()} plot as PNG` }, "PNG");
    const plot = el("div", { id: `plot-${spec.id}`, class: "plot", role: "group", // "img" may not hold Plotly's buttons
      "aria-labelledby": `title-${spec.id}` });
    grid.append(el("figure", { class: "plot-card" }, el("figcaption", {}, heading, button), plot));
  }
}

function referenceTraces(spec, result) {
  const refs = result?.reference_curves;
  const curve = refs?.[spec.quantity]?.[spec.joint];
  if (!curve) return [];
  const who = `${refs.population}${spec.quantity === "moment" && refs.group === "children" ? " (children)" : ""}`;
  const name = `Human ${spec.quantity}: ${who}, n = ${refs.n}`;
  return [
    ...bandTraces(PERCENT, curve.mean, curve.sd, name),
    lineTrace(PERCENT, curve.mean, `${name}, mean`, STYLE.referenceMean, "reference-mean"),
  ];
}

function modelTraces(spec, result, state, labels, normalCycle) {
  const cycle = result?.cycle;
  const x = cycle?.percent || PERCENT;
  const traces = [];
  if (cycle) {
    const other = state.side === "right" ? "left" : "right";
    if (state.otherLeg && cycle.legs?.[other]) {
      traces.push(lineTrace(x, cycle.legs[other][spec.key], labels.otherLeg, STYLE.otherLeg, "other-leg"));
    }
    const leg = cycle.legs?.[state.side] || cycle;
    traces.push(lineTrace(x, leg[spec.key], labels.pathological, STYLE.pathological, "pathological"));
  }
  // the thinner dashed normal gait on top, so that it shows where the two coincide
  const normal = cycle?.normal?.[state.side] || normalCycle?.[state.side];
  if (normal) traces.push(lineTrace(x, normal[spec.key], "Model, normal gait", STYLE.normal, "normal"));
  return traces;
}

function toeOffs(result, state, normalCycle) {
  const cycle = result?.cycle;
  return {
    human: result?.phases?.human_toe_off_pct,
    normal: (cycle?.normal || normalCycle)?.[state.side]?.toe_off_pct,
    pathological: cycle?.legs?.[state.side]?.toe_off_pct,
  };
}

/** Draw every cycle plot for `result` (may be null: reference-free, empty plots with a note). */
export function renderCyclePlots(result, state, labels, normalCycle = null, note = null) {
  const phases = phaseList(result, state.phases);
  const deco = phaseDecorations(phases, toeOffs(result, state, normalCycle));
  const jobs = CYCLE_PLOTS.map((spec) => {
    const title = plotTitle(spec, state);
    $(`title-${spec.id}`).textContent = title;
    const data = [...referenceTraces(spec, result), ...modelTraces(spec, result, state, labels, normalCycle)];
    const layout = cycleLayout(spec.yTitle, { shapes: deco.shapes, annotations: note ? [noteAnnotation(note)] : [] });
    for (const d of decorators) d.decorate?.(spec, data, layout, state);
    return draw($(`plot-${spec.id}`), data, layout, { lazy: true, labels: deco.labels });
  });
  return Promise.all(jobs);
}

/** Legend entries (shared by the six plots) for the HTML legend. */
export function legendEntries(result, state, labels) {
  const refs = result?.reference_curves;
  const entries = [];
  if (refs) {
    entries.push({ kind: "band", text: `Human mean ± 1 SD — ${refs.title}; ${refs.population}, n = ${refs.n}` });
  }
  entries.push({ kind: "normal", text: "Model, normal gait", style: STYLE.normal });
  const missing = result && !result.cycle ? " (no gait cycle)" : "";
  entries.push({ kind: "pathological", text: labels.pathological + missing, style: STYLE.pathological });
  if (state.otherLeg) entries.push({ kind: "other-leg", text: labels.otherLeg, style: STYLE.otherLeg });
  for (const d of decorators) entries.push(...(d.legend?.() || []));
  if (refs?.group === "children") {
    entries.push({ kind: "note", text: `Human moments: children, scaled to the model's ${MODEL_MASS_KG} kg` });
  } else if (refs) {
    entries.push({ kind: "note", text: `Human moments scaled to the model's ${MODEL_MASS_KG} kg` });
  }
  return entries;
}
