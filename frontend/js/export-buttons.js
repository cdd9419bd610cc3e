// The buttons that take the case out of the page: the result as JSON and CSV, a plot as PNG, the page's link.

import { plotTitle } from "./cycle-plots.js";
import { $ } from "./dom.js";
import { downloadCSV, downloadJSON, downloadPNG } from "./downloads.js";
import { renderError } from "./status.js";
import { traceLabels } from "./view.js";

/** The PNG buttons of the plots outside the cycle-plot grids: plot id → [title, file-name suffix]. */
const PLOT_PNGS = {
  heatmap: ["Deviation per Rancho phase", "heatmap"],
  "sweep-gps": ["Sagittal GPS vs severity", "sweep_gps"],
  "sweep-effort": ["Control effort vs severity", "sweep_effort"],
  "sweep-gvs": ["GVS vs the model's normal gait, by severity", "sweep_gvs"],
  "sweep-change": ["Effort change from the model's normal gait, by severity", "sweep_effort_change"],
  grf: ["Normal ground reaction on the stance foot", "grf"],
};

/**
 * Wire the page's download and copy-link buttons; returns the PNG download of a cycle plot (its CYCLE_PLOTS spec).
 * @param {object} page
 * @param {() => object} page.getState  the state shown
 * @param {() => boolean} page.hasResult  a result is shown (the JSON is its full form)
 * @param {Map} page.presets  preset name → preset (names the case in a PNG's title)
 */
export function bindExportButtons({ getState, hasResult, presets }) {
  const failed = (error) => renderError($("status"), error);
  $("download-json").addEventListener("click", () => hasResult() && downloadJSON(getState()).catch(failed));
  $("download-csv").addEventListener("click", () => downloadCSV(getState()).catch(failed));
  $("copy-link").addEventListener("click", async () => {
    try {
      await navigator.clipboard.writeText(location.href);
      $("copy-link").textContent = "Link copied";
    } catch {
      window.prompt("Copy this link:", location.href);
    }
    setTimeout(() => { $("copy-link").textContent = "Copy link"; }, 2000);
  });
  const png = (node, title, what) => {
    const state = getState();
    return downloadPNG(state, node, `${title} — ${traceLabels(state, presets).pathological}`, what);
  };
  for (const [id, [title, what]] of Object.entries(PLOT_PNGS)) {
    $(`png-${id}`).addEventListener("click", () => png($(`plot-${id}`), title, what));
  }
  return (spec) => png($(`plot-${spec.id}`), plotTitle(spec, getState()), spec.id);
}
