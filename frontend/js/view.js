// Drawing a result (or its absence) on the whole page: status, legend, cycle plots, summary, heat map,
// stick figure and the download buttons.

import { contactSentence, renderGroundReaction } from "./contact.js";
import { legendEntries, renderCyclePlots } from "./cycle-plots.js";
import { $ } from "./dom.js";
import { renderHeatmap } from "./heatmap.js";
import { renderLegend } from "./legend.js";
import { STYLE } from "./palette.js";
import { phaseList } from "./phases.js";
import { describeStatus, renderStatus } from "./status.js";
import { clearSummary, renderSummary } from "./summary.js";
import { renderTimelinePlots } from "./timeline-plots.js";

/** Trace labels that name the simulated case. */
export function traceLabels(state, presets) {
  const preset = presets.get(state.preset);
  const title = preset ? preset.title.replace(/\s*\(.*\)$/, "") : state.preset;
  const severity = state.preset === "normal" ? "" : ` ${state.severity} %`;
  const custom = state.custom.length ? ` + ${state.custom.length} custom` : "";
  const other = state.side === "right" ? "left" : "right";
  return {
    pathological: `Model, ${title}${severity}${custom} — ${state.side} leg`,
    otherLeg: `Model, ${title}${severity}${custom} — ${other} leg`,
  };
}

/**
 * Everything that shows `result`; resolves when every plot is drawn (those out of the window after the ones in
 * it, plot-base.draw's `lazy`). `normalCycle` (the model's normal gait) and `refs` (reference curves) stand in
 * when the result has none.
 */
export function renderResult(given, state, presets, stick, { normalCycle = null, refs = null } = {}) {
  const result = given.reference_curves || !refs ? given : { ...given, reference_curves: refs };
  const labels = traceLabels(state, presets);
  renderStatus($("status"), result, contactSentence(result));
  // a failed walk on a time axis: always without a cycle, on request when it has one (its last cycle)
  $("timeline-option").hidden = !(result.cycle && result.timeline);
  const timeline = result.timeline && (!result.cycle || state.showTimeline);
  renderLegend($("legend"), timeline ? timelineLegend(labels) : legendEntries(result, state, labels));
  const note = result.cycle ? null : `No gait cycle to plot:<br>${describeStatus(result).headline.split(" — ")[0].toLowerCase()}`;
  const drawn = [
    timeline ? renderTimelinePlots(result, state, labels)
      : renderCyclePlots(result, state, labels, result.cycle ? null : normalCycle, note),
    renderHeatmap($("plot-heatmap"), result.comparison?.reference, state.heatUnit, { lazy: true }),
  ];
  $("grf-card").hidden = !state.showGrf;
  if (state.showGrf) drawn.push(renderGroundReaction($("plot-grf"), result));
  renderSummary(result);
  $("stick-h").textContent = timeline ? "The biped up to the failure" : "The biped over one cycle";
  if (timeline) stick.setTimeline(result.timeline);
  else {
    stick.setData(result.stick_figure, phaseList(result, state.phases), result.spatiotemporal?.stride_time_s,
      { side: result.cycle?.side, toeOffPct: result.cycle?.legs?.[result.cycle?.side]?.toe_off_pct,
        timing: state.phases });
  }
  $("download-csv").disabled = !result.cycle;
  $("download-json").disabled = false;
  return Promise.all(drawn);
}

/** The legend of a failure's time axis: the simulated leg only (humans and the normal gait have cycles). */
function timelineLegend(labels) {
  return [
    { kind: "pathological", text: `${labels.pathological}, up to the failure`, style: STYLE.pathological },
    { kind: "note", text: "What was simulated, against time, up to the failure; no human or normal-gait "
      + "curves on a time axis" },
  ];
}

/** Plots with the reference only (no result yet). */
export function renderEmpty(state, presets, note, refs = null) {
  const labels = traceLabels(state, presets);
  const result = refs ? { reference_curves: refs } : null;
  renderLegend($("legend"), legendEntries(result, state, labels));
  clearSummary(note);
  return Promise.all([
    renderCyclePlots(result, state, labels, null, note),
    renderHeatmap($("plot-heatmap"), null, state.heatUnit, { lazy: true }),
  ]);
}
