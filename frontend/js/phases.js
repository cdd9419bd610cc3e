// Rancho Los Amigos phases: shaded spans, labels and the stance/swing boundaries drawn on every cycle plot.

import { meta, phaseLongName } from "./meta.js";
import { STYLE, phaseRowPx, plotFontSize } from "./palette.js";

/** The human standard phases (GET /api/meta), drawn before any result has arrived. */
const standardPhases = () => meta.phases;

/** The phase list to draw: the human standard, or the model's own timing when asked and available. */
export function phaseList(result, timing) {
  const phases = result?.phases;
  if (!phases) return standardPhases();
  return (timing === "model" ? phases.model : phases.standard) || standardPhases();
}

/** The phase containing `percent`. */
export function phaseAt(phases, percent) {
  return phases.find((p) => percent >= p.start_pct && percent < p.end_pct) || phases[phases.length - 1];
}

function vline(x, style) {
  return {
    type: "line", xref: "x", yref: "paper", x0: x, x1: x, y0: 0, y1: 1, layer: "above",
    line: { color: style.color, width: style.width, dash: style.dash },
  };
}

/**
 * Shapes and labels of one cycle plot: alternate phases shaded, a label over each phase, and the toe-off
 * (stance/swing boundary) of the reference (human standard), of the model's normal gait and of the
 * pathological gait. The labels are Plotly annotations, drawn by plot-labels.js.
 */
export function phaseDecorations(phases, toeOffs) {
  // every other phase shaded, as one shape (one per phase costs Plotly more on each redraw)
  const shaded = phases.filter((_, i) => i % 2).map((p) => `M${p.start_pct},0H${p.end_pct}V1H${p.start_pct}Z`);
  const shapes = [{ type: "path", xref: "x", yref: "paper", path: shaded.join(""), layer: "below",
    fillcolor: "rgba(0, 0, 0, 0.055)", line: { width: 0 }, name: "phase-shading" }];
  // A phase too short for its label (IC, ~2 %) is labelled just left of its start, in the margin; every
  // other label sits one row higher, so that neighbours never run together on a narrow plot.
  const labels = phases.map((p, i) => {
    const narrow = p.end_pct - p.start_pct < 4;
    return {
      xref: "x", yref: "paper", x: narrow ? p.start_pct : (p.start_pct + p.end_pct) / 2, y: 1,
      yshift: i % 2 ? phaseRowPx() : 0,
      xanchor: narrow ? "right" : "center", yanchor: "bottom", showarrow: false, text: p.name,
      font: { size: plotFontSize() - 2, color: "#333333" }, hovertext: phaseLongName(p.name), name: "phase-label",
    };
  });
  const boundaries = [
    { x: toeOffs.human ?? meta.human_toe_off_pct, style: STYLE.humanToeOff, label: "TO human" },
    { x: toeOffs.normal, style: { ...STYLE.normal, width: 1.5 }, label: "TO model" },
    { x: toeOffs.pathological, style: { ...STYLE.pathological, width: 1.5, dash: "dashdot" }, label: "TO patho" },
  ].filter((b) => Number.isFinite(b.x));
  for (const [i, b] of boundaries.entries()) {
    shapes.push(vline(b.x, b.style));
    labels.push({
      xref: "x", yref: "paper", x: b.x, y: 0.02 + 0.09 * i, xanchor: "left", yanchor: "bottom",
      showarrow: false, text: b.label, font: { size: plotFontSize() - 3, color: b.style.color },
      bgcolor: "rgba(255, 255, 255, 0.75)", name: "toe-off-label",
    });
  }
  return { shapes, labels };
}
