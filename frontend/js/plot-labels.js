// Text labels over a plot (the phase names and toe-off marks of the cycle plots) in an HTML layer of their own:
// Plotly lays out every annotation again on each redraw, about a third of a cycle plot's redraw
// (benchmarks/bench_page.py; docs/speed.md), while these labels seldom change. They are Plotly annotations
// (xref "x", yref "paper"), so that the PNG of a plot draws them as Plotly would (plotPNG, labelsOf).

const layers = new WeakMap(); // plot node → {area, labels, key, range}

/** The label layer of `node`: a div over its plot area (inside the margins), created once. */
function layerOf(node) {
  if (!layers.has(node)) {
    const area = document.createElement("div");
    area.className = "plot-labels";
    node.append(area); // after Plotly's own container: drawn over it
    const layer = { area, labels: [], key: "", range: null };
    layers.set(node, layer);
    node.on?.("plotly_relayout", () => place(layer, node.layout?.xaxis?.range)); // a zoom or its reset
  }
  return layers.get(node);
}

/** Where each label sits along x for the x-axis `range` ([min, max], data units); hidden outside it, as
 * Plotly hides an annotation off its axis. */
function place(layer, range) {
  if (!range || String(range) === String(layer.range)) return;
  layer.range = [...range];
  const [lo, hi] = range;
  for (const [i, span] of [...layer.area.children].entries()) {
    const fraction = (layer.labels[i].x - lo) / (hi - lo);
    span.hidden = fraction < 0 || fraction > 1;
    span.style.left = `${100 * fraction}%`;
  }
}

const SHIFT_X = { left: "0", center: "-50%", right: "-100%" };

function labelSpan(label) {
  const span = document.createElement("span");
  span.className = "plot-label";
  span.dataset.name = label.name;
  span.textContent = label.text;
  if (label.hovertext) span.title = label.hovertext;
  const { style } = span;
  style.bottom = `calc(${100 * label.y}% + ${label.yshift || 0}px)`;
  style.transform = `translateX(${SHIFT_X[label.xanchor || "center"]})`;
  style.fontSize = `${label.font.size}px`;
  style.color = label.font.color;
  if (label.bgcolor) style.background = label.bgcolor;
  return span;
}

/**
 * Draw `labels` (annotations with xref "x", yref "paper", yanchor "bottom": x, y, yshift, xanchor, text,
 * font {size, color}, bgcolor, hovertext, name) over `node`, a plot drawn with `layout` (its margin, font
 * family and x range place them). Only what changed is touched.
 */
export function setLabels(node, labels, layout) {
  const layer = layerOf(node);
  const { l, r, t, b } = layout.margin;
  Object.assign(layer.area.style, { left: `${l}px`, right: `${r}px`, top: `${t}px`, bottom: `${b}px`,
    fontFamily: layout.font.family });
  const key = JSON.stringify(labels);
  if (key !== layer.key) {
    layer.key = key;
    layer.labels = labels;
    layer.range = null;
    layer.area.replaceChildren(...labels.map(labelSpan));
  }
  place(layer, layout.xaxis.range);
}

/** The labels drawn over `node` (none if it has no layer). */
export const labelsOf = (node) => layers.get(node)?.labels || [];
