// Downloads: the gait cycle as CSV (from the API), the full result as JSON, each plot as PNG.

import { api } from "./api.js";
import { plotPNG } from "./plot-base.js";
import { simulateBody } from "./state.js";

/** A file name describing the state: pathogait_<preset>_<severity>pct_<side>[_<what>].<ext>. */
export function fileName(state, ext, what = "") {
  const severity = String(state.severity).replace(".", "p");
  const custom = state.custom.length ? `_custom${state.custom.length}` : "";
  return `pathogait_${state.preset}_${severity}pct_${state.side}${custom}${what ? `_${what}` : ""}.${ext}`;
}

function save(href, name) {
  const link = document.createElement("a");
  link.href = href;
  link.download = name;
  link.rel = "noopener";
  document.body.append(link);
  link.click();
  link.remove();
}

function saveBlob(blob, name) {
  const url = URL.createObjectURL(blob);
  save(url, name);
  setTimeout(() => URL.revokeObjectURL(url), 10_000);
}

/** CSV of the gait cycle of the state's simulation (a cached request on the server). */
export async function downloadCSV(state) {
  const text = await api.simulateCSV(simulateBody(state));
  saveBlob(new Blob([text], { type: "text/csv" }), fileName(state, "csv"));
}

/** The full simulation result as JSON (`?detail=full`, a cached request on the server). */
export async function downloadJSON(state) {
  const result = await api.simulateFull(simulateBody(state));
  saveBlob(new Blob([JSON.stringify(result, null, 1)], { type: "application/json" }), fileName(state, "json"));
}

/** One plot as a PNG with its title and legend. */
export async function downloadPNG(state, node, title, what) {
  save(await plotPNG(node, title), fileName(state, "png", what));
}
