// Plotly plumbing shared by every plot: the common layout, the grey mean ± SD band, drawing and PNG export.

import { STYLE, phaseRowPx, plotFontSize } from "./palette.js";
import { labelsOf, setLabels } from "./plot-labels.js";

/** No mode bar: the page has one PNG path (the PNG button: title and legend included), nothing goes to a
 * cloud, and no toolbar buttons crowd the keyboard order. Drag to zoom, double-click to reset. */
export const PLOT_CONFIG = {
  displayModeBar: false,
  displaylogo: false,
  showSendToCloud: false,
  doubleClick: "reset",
  responsive: true,
};

/** Tick labels drawn whole wherever they fall: the margins hold them, and Plotly's default ("hide past div")
 * measures every label against the plot's edges on each redraw (0.83–0.91 of a cycle plot's redraw without it,
 * docs/speed.md). */
export const TICK_LABELS = { ticklabeloverflow: "allow" };

/** Layout of a plot over the gait cycle (0–100 %). */
export function cycleLayout(yTitle, extra = {}) {
  const size = plotFontSize();
  return {
    // two rows of phase labels above the plot; on the right, half of the last x tick label ("100", ~1.7 em)
    margin: { l: 58, r: Math.ceil(size), t: 26 + phaseRowPx(), b: 44 },
    font: { family: "system-ui, -apple-system, 'Segoe UI', Roboto, sans-serif", size, color: "#222222" },
    xaxis: { title: { text: "% gait cycle" }, range: [0, 100], dtick: 20, zeroline: false, fixedrange: false,
      showgrid: true, gridcolor: "#E6E6E6", ...TICK_LABELS },
    yaxis: { title: { text: yTitle }, zeroline: true, zerolinecolor: "#BBBBBB", gridcolor: "#E6E6E6", ...TICK_LABELS },
    showlegend: false,
    hovermode: "x unified",
    plot_bgcolor: "#FFFFFF",
    paper_bgcolor: "#FFFFFF",
    ...extra,
  };
}

/** Two traces drawing mean ± sd as a filled band (lower edge, then upper edge filled to it). */
export function bandTraces(x, mean, sd, name) {
  const edge = (sign) => mean.map((m, i) => (m === null || sd[i] === null ? null : m + sign * sd[i]));
  const common = { x, type: "scatter", mode: "lines", line: { width: 0 }, hoverinfo: "skip", showlegend: false };
  return [
    { ...common, y: edge(-1), name: `${name} −1 SD`, meta: "band-lower" },
    { ...common, y: edge(1), name: `${name} ±1 SD`, meta: "band", fill: "tonexty", fillcolor: STYLE.band.fill },
  ];
}

/** A line trace with one of the fixed styles of palette.STYLE. */
export function lineTrace(x, y, name, style, meta, hovertemplate = "%{y:.1f}") {
  return {
    x, y, name, meta, type: "scatter", mode: "lines",
    line: { color: style.color, width: style.width, dash: style.dash },
    hovertemplate: `${name}: ${hovertemplate}<extra></extra>`,
  };
}

/** A centred note in an otherwise empty plot. */
export function noteAnnotation(text) {
  return {
    xref: "paper", yref: "paper", x: 0.5, y: 0.5, showarrow: false, text, name: "note",
    font: { size: plotFontSize() + 1, color: "#555555" }, bgcolor: "rgba(255, 255, 255, 0.85)",
  };
}

const drawnFigures = new WeakMap(); // plot node → JSON of the figure it shows
const pending = new Map(); // plot node out of sight → {data, layout, labels, figure, resolves} to draw when seen
const inView = new WeakMap(); // plot node → whether it intersects the window (as last reported)
const inViewDraws = new Set(); // the draws started in view, until they are done
let draining = false;
const PAINT_WAIT_MS = 100; // the longest wait (ms) for a frame before the plots out of sight are drawn

const seen = new IntersectionObserver((entries) => {
  for (const entry of entries) {
    inView.set(entry.target, entry.isIntersecting);
    if (entry.isIntersecting && pending.has(entry.target)) drawPending(entry.target);
  }
});

/** Forget the figure waiting for `node`, if any, resolving its promises with `drawn`. */
function settle(node, drawn) {
  for (const resolve of pending.get(node)?.resolves || []) resolve(drawn);
  pending.delete(node);
}

function drawNow(node, data, layout, labels, figure) {
  drawnFigures.set(node, figure);
  const drawn = window.Plotly.react(node, data, layout, PLOT_CONFIG);
  if (labels) setLabels(node, labels, layout);
  settle(node, drawn);
  return drawn;
}

function drawPending(node) {
  const { data, layout, labels, figure } = pending.get(node);
  drawNow(node, data, layout, labels, figure);
}

/** The plots out of sight, one per task after the next paint (so that the plots in view show first), or
 * after PAINT_WAIT_MS where no frame comes (a hidden tab). */
function drainLater() {
  if (draining) return;
  draining = true;
  const next = () => {
    const [node] = pending.keys();
    if (!node) {
      draining = false;
      return;
    }
    drawPending(node);
    setTimeout(next, 0);
  };
  let started = false;
  const start = () => {
    if (!started) setTimeout(next, 0);
    started = true;
  };
  requestAnimationFrame(start);
  setTimeout(start, PAINT_WAIT_MS);
}

/**
 * Draw or update a plot in place, only if its figure changed: Plotly.react redraws the whole plot, at about
 * a quarter of a new figure's cost even when nothing changed (benchmarks/bench_page.py; docs/speed.md).
 * `lazy`: a plot out of the window is drawn when it comes into view or after the plots in view have been
 * painted, whichever is first (a newer figure for it replaces the one waiting); the promise resolves then.
 * `labels`: annotations drawn over the plot by plot-labels.js instead of by Plotly (a cycle plot's phases).
 */
export function draw(node, data, layout, { lazy = false, labels = null } = {}) {
  const figure = JSON.stringify([data, layout, labels]);
  if (drawnFigures.get(node) === figure && node.classList.contains("js-plotly-plot")) {
    settle(node, node);
    return Promise.resolve(node);
  }
  if (lazy && !inView.has(node)) seen.observe(node); // unknown until the observer reports: drawn now
  if (!lazy || inView.get(node) !== false) {
    const drawn = drawNow(node, data, layout, labels, figure);
    inViewDraws.add(drawn);
    const done = () => inViewDraws.delete(drawn);
    drawn.then(done, done);
    return drawn;
  }
  return new Promise((resolve) => {
    pending.set(node, { data, layout, labels, figure,
      resolves: [...(pending.get(node)?.resolves || []), resolve] });
    drainLater();
  });
}

/** Resolves when the plots being drawn in view are drawn (the lazy ones out of sight may still wait). */
export const drawnInView = () => Promise.allSettled([...inViewDraws]);

/** Fit every drawn plot to its container again (after a layout change such as projector mode). */
export function resizeAll() {
  for (const node of document.querySelectorAll(".plot.js-plotly-plot")) window.Plotly.Plots.resize(node);
}

/**
 * The plot as a PNG data URL, with a title, a legend and its labels (plot-labels.js) so the file stands on its
 * own.
 * @param {HTMLElement} node  a drawn plot
 */
export function plotPNG(node, title) {
  const layout = {
    ...node.layout,
    annotations: [...(node.layout.annotations || []), ...labelsOf(node)],
    title: { text: title, x: 0.02, font: { size: 14 } },
    showlegend: true,
    legend: { orientation: "h", y: -0.25, font: { size: 10 } },
    margin: { ...node.layout.margin, t: 60, b: 110 },
  };
  const data = node.data.map((t) => ({ ...t, showlegend: t.meta !== "band-lower" }));
  return window.Plotly.toImage({ data, layout }, { format: "png", width: 900, height: 560, scale: 1 });
}
