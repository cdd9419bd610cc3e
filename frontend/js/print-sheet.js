// The printed case sheet's header (css/print.css): what is compared, under which reference, and when.

import { $, el, fill } from "./dom.js";
import { scenarioLabel } from "./scenarios.js";

/** Fill #print-inputs (shown only in print) from the live state, the pins and the measured gait. */
export function renderPrintInputs(state, presets, pins, measured, referenceTitle) {
  const item = (term, text) => [el("dt", {}, term), el("dd", {}, text)];
  const g = state.gait;
  fill($("print-inputs"),
    el("h2", {}, "pathogait case sheet"),
    el("dl", {},
      item("Live scenario", scenarioLabel(state, presets)),
      item("Gait", `SL ${g.step_length} m, Vp ${g.speed} m/s, Hm ${g.clearance} m, σ ${g.knee_bias} rad `
        + `(${g.step_length_reading}), at most ${state.maxSteps} steps`),
      item("Human reference", `${referenceTitle || state.reference}; hip as ${state.hip.replace("_", " ")}`),
      pins.flatMap((p, i) => item(`Pinned ${i + 1}`, p.label)),
      measured ? item("Measured gait", measured.name) : null,
      item("Printed", new Date().toISOString().slice(0, 16).replace("T", " ") + " UTC"),
      item("Link", location.href)));
}
