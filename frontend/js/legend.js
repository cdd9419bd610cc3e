// The legend shared by the cycle plots: a swatch per series, drawn in the series' own colour and dash.

import { fill } from "./dom.js";
import { STYLE } from "./palette.js";

const SVG = "http://www.w3.org/2000/svg";
const DASH = { solid: "", dash: "7 4", dot: "2 3", dashdot: "7 3 2 3", longdash: "11 4", longdashdot: "11 3 2 3" };

function swatch(entry) {
  const svg = document.createElementNS(SVG, "svg");
  svg.setAttribute("width", "34");
  svg.setAttribute("height", "14");
  svg.setAttribute("aria-hidden", "true");
  if (entry.kind === "band") {
    const rect = document.createElementNS(SVG, "rect");
    Object.entries({ x: 1, y: 2, width: 32, height: 10, fill: STYLE.band.fill }).forEach(([k, v]) => rect.setAttribute(k, v));
    svg.append(rect);
  }
  const style = entry.kind === "band" ? STYLE.referenceMean : entry.style;
  if (style) {
    const line = document.createElementNS(SVG, "line");
    const attrs = { x1: 1, x2: 33, y1: 7, y2: 7, stroke: style.color, "stroke-width": style.width,
      "stroke-dasharray": DASH[style.dash] || "" };
    Object.entries(attrs).forEach(([k, v]) => line.setAttribute(k, v));
    svg.append(line);
  }
  return svg;
}

/** Render legend entries ({kind, text, style}) into `node` (a <ul>). */
export function renderLegend(node, entries) {
  fill(node, entries.map((entry) => {
    const item = document.createElement("li");
    item.className = `legend-${entry.kind}`;
    if (entry.kind !== "note") item.append(swatch(entry));
    item.append(document.createTextNode(entry.text));
    return item;
  }));
}
