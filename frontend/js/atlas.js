// The "Walkability atlas" section: two axes and a measure, run/cancel, progress polled from the server
// (POST /api/atlas, GET /api/atlas/{id}?since=, DELETE to cancel), and a heat map of the chosen measure with
// the walkable boundary; a click on a cell opens it in the main view.

import { api } from "./api.js";
import { $, el, fmt } from "./dom.js";
import { ATLAS_MAX_VALUES, ATLAS_MEASURES, atlasBody } from "./atlas-state.js";
import { OKABE_ITO, plotFontSize } from "./palette.js";
import { draw, noteAnnotation } from "./plot-base.js";
import { simulateBody } from "./state.js";

const POLL_MS = 250;
const WALKING = ["walking-converged", "walking-not-converged"];
const NOT_WALKING = ["fell", "failed"];
const sleep = (ms) => new Promise((resolve) => { setTimeout(resolve, ms); });

/** The value of `measure` in a cell (walking as 1/0; null where there is no walk to measure). */
export function cellValue(cell, measure) {
  if (measure === "walking") {
    if (WALKING.includes(cell.status)) return 1;
    return NOT_WALKING.includes(cell.status) ? 0 : null;
  }
  const value = cell[measure];
  return value === undefined ? null : value;
}

/** z, hover text and the not-walking mask (rows: y values, columns: x values) of the cells received. */
export function atlasGrid(job, cells, measure) {
  const blank = () => job.y.values.map(() => job.x.values.map(() => null));
  const z = blank();
  const text = blank();
  const fails = blank();
  for (const c of cells) {
    z[c.iy][c.ix] = cellValue(c, measure);
    if (NOT_WALKING.includes(c.status)) fails[c.iy][c.ix] = 1;
    const why = c.cause ? ` (${c.cause}${c.failure_step ? `, step ${c.failure_step}` : ""})` : "";
    text[c.iy][c.ix] = [
      `${job.x.name} ${fmt(c[job.x.name], 3)} ${job.x.unit}, ${job.y.name} ${fmt(c[job.y.name], 3)} ${job.y.unit}`,
      `${c.status}${why}, ${c.steps} steps`,
      `step time ${fmt(c.step_time_s, 3)} s, GPS vs human ${fmt(c.sagittal_gps_deg)}°, vs normal ${fmt(c.sagittal_gps_normal_deg)}°`,
      `effort ${fmt(c.effort_total_nms)} N m s, smallest normal reaction ${fmt(c.min_normal_force_n, 0)} N`,
    ].join("<br>");
  }
  return { z, text, fails };
}

/** Plotly line coordinates of the boundary segments (null between segments). */
export function boundaryLine(segments) {
  const x = [];
  const y = [];
  for (const s of segments || []) {
    x.push(s.x0, s.x1, null);
    y.push(s.y0, s.y1, null);
  }
  return { x, y };
}

export class AtlasView {
  /**
   * @param {() => object} getState  the page state
   * @param {(values: object) => boolean} onOpen  open a cell ({axis name: value}) in the main view; false if
   *   an axis is not an input of the main view
   * @param {() => void} onInputs  an atlas input changed (the URL follows)
   */
  constructor({ getState, onOpen, onInputs }) {
    Object.assign(this, { getState, onOpen, onInputs });
    this.axes = new Map();
    this.job = null;
    this.cells = [];
    this.controller = null;
    this.ran = false;
    this.build();
  }

  build() {
    const axis = (which) => el("div", { class: "atlas-axis" },
      el("label", { for: `atlas-${which}-name` }, `${which.toUpperCase()} axis`),
      el("select", { id: `atlas-${which}-name` }),
      el("label", { for: `atlas-${which}-lo` }, "from"), el("input", { type: "number", id: `atlas-${which}-lo`, step: "any" }),
      el("label", { for: `atlas-${which}-hi` }, "to"), el("input", { type: "number", id: `atlas-${which}-hi`, step: "any" }),
      el("label", { for: `atlas-${which}-n` }, "values"),
      el("input", { type: "number", id: `atlas-${which}-n`, min: "2", max: String(ATLAS_MAX_VALUES), step: "1" }));
    const measure = el("select", { id: "atlas-measure" },
      ATLAS_MEASURES.map(([key, label]) => el("option", { value: key }, label)));
    $("atlas").replaceChildren(
      el("h2", { id: "atlas-h" }, "Walkability atlas"),
      el("p", { class: "hint" }, "The preset (without custom modifiers) over a grid of two parameters, the others as "
        + "set on the left. Grey cells fell or failed; the black line is the walkable boundary. Click a cell to open it above."),
      el("div", { class: "atlas-inputs" }, axis("x"), axis("y"),
        el("div", { class: "atlas-axis" }, el("label", { for: "atlas-measure" }, "Colour by"), measure,
          el("button", { type: "button", id: "atlas-run" }, "Run atlas"),
          el("button", { type: "button", id: "atlas-cancel", hidden: true }, "Cancel"))),
      el("p", { id: "atlas-error", class: "form-error", role: "alert" }),
      el("div", { class: "sweep-progress" },
        el("progress", { id: "atlas-progress", max: "1", value: "0", "aria-labelledby": "atlas-progress-text" }),
        el("span", { id: "atlas-progress-text", role: "status" })),
      el("figure", { class: "plot-card" }, el("div", { id: "plot-atlas", class: "plot plot-atlas", role: "img",
        "aria-labelledby": "atlas-h" })));
    $("atlas-run").addEventListener("click", () => this.run());
    $("atlas-cancel").addEventListener("click", () => this.cancel());
    measure.addEventListener("change", () => { this.onInputs(); this.draw(); });
    for (const which of ["x", "y"]) {
      for (const part of ["name", "lo", "hi", "n"]) $(`atlas-${which}-${part}`).addEventListener("change", () => {
        if (part === "name") this.resetRange(which);
        this.onInputs();
      });
    }
  }

  /** Axis names, units and ranges from the server for this preset (severity's range is the preset's). */
  async setAxes(preset) {
    const axes = await api.atlasAxes(preset);
    this.axes = new Map(axes.map((a) => [a.name, a]));
    this.axesPreset = preset;
    for (const which of ["x", "y"]) {
      const select = $(`atlas-${which}-name`);
      const chosen = select.value;
      select.replaceChildren(...axes.map((a) => el("option", { value: a.name }, `${a.description} (${a.unit})`)));
      if (chosen) select.value = chosen;
      this.limitRange(which);
    }
  }

  limitRange(which) {
    const a = this.axes.get($(`atlas-${which}-name`).value);
    if (!a) return;
    for (const part of ["lo", "hi"]) Object.assign($(`atlas-${which}-${part}`), { min: String(a.lo), max: String(a.hi) });
  }

  resetRange(which) {
    const a = this.axes.get($(`atlas-${which}-name`).value);
    this.limitRange(which);
    if (!a) return;
    $(`atlas-${which}-lo`).value = String(a.lo);
    $(`atlas-${which}-hi`).value = String(a.hi);
  }

  /** The atlas inputs as part of the page state (`run`: an atlas was started, so a link reruns it). */
  inputs() {
    const axis = (which) => ({ name: $(`atlas-${which}-name`).value, lo: Number($(`atlas-${which}-lo`).value),
      hi: Number($(`atlas-${which}-hi`).value), n: Number($(`atlas-${which}-n`).value) });
    return { x: axis("x"), y: axis("y"), measure: $("atlas-measure").value, run: this.ran };
  }

  setInputs(atlas) {
    for (const which of ["x", "y"]) {
      const a = atlas[which];
      $(`atlas-${which}-name`).value = a.name;
      $(`atlas-${which}-lo`).value = String(a.lo);
      $(`atlas-${which}-hi`).value = String(a.hi);
      $(`atlas-${which}-n`).value = String(a.n);
      this.limitRange(which);
    }
    $("atlas-measure").value = atlas.measure;
    this.ran = atlas.run;
  }

  /** The first problem with the inputs (checked against the server's ranges), or "". */
  problem() {
    const { x, y } = this.inputs();
    for (const [which, a] of [["x", x], ["y", y]]) {
      const range = this.axes.get(a.name);
      if (!range) return `${which}: choose a parameter`;
      if (!(a.lo < a.hi)) return `${which}: "from" must be below "to"`;
      if (a.lo < range.lo || a.hi > range.hi) return `${which}: ${a.name} must lie in [${+range.lo.toFixed(3)}, ${+range.hi.toFixed(3)}] ${range.unit}`;
      if (!(Number.isInteger(a.n) && a.n >= 2 && a.n <= ATLAS_MAX_VALUES)) return `${which}: 2 to ${ATLAS_MAX_VALUES} values`;
    }
    return x.name === y.name ? "the two axes must vary different parameters" : "";
  }

  setBusy(busy, text) {
    $("atlas").dataset.state = busy ? "running" : this.job ? this.job.state : "idle";
    $("atlas-run").disabled = busy;
    $("atlas-cancel").hidden = !busy;
    $("atlas-progress-text").textContent = text;
  }

  async run() {
    await this.cancel();
    const state = this.getState();
    if (this.axesPreset !== state.preset) await this.setAxes(state.preset);  // severity's range is the preset's
    const problem = this.problem();
    $("atlas-error").textContent = problem;
    if (problem) return;
    this.ran = true;
    this.onInputs();
    const controller = new AbortController();
    this.controller = controller;
    this.cells = [];
    const started = performance.now();
    try {
      this.job = await api.atlas(atlasBody(simulateBody(state), this.inputs()), controller.signal);
      this.cells = [...this.job.cells];
      this.setBusy(true, "Simulating the atlas…");
      this.progress();
      while (this.job.state === "running") {
        await sleep(POLL_MS);
        if (controller.signal.aborted) return;
        const next = await api.atlasProgress(this.job.id, this.cells.length, controller.signal);
        this.cells.push(...next.cells);
        this.job = next;
        this.progress();
      }
      const seconds = ((performance.now() - started) / 1000).toFixed(1);
      this.setBusy(false, `${this.job.done} of ${this.job.total} cells in ${seconds} s (${this.job.state}).`);
    } catch (error) {
      if (error.name !== "AbortError") this.setBusy(false, `Atlas stopped: ${error.message}`);
    } finally {
      if (this.controller === controller) this.controller = null;
      this.draw();
    }
  }

  progress() {
    $("atlas-progress").max = this.job.total;
    $("atlas-progress").value = this.job.done;
    $("atlas").dataset.cells = String(this.cells.length);
    this.setBusy(this.job.state === "running", `${this.job.done} of ${this.job.total} cells simulated…`);
    this.draw();
  }

  async cancel() {
    if (!this.controller) return;
    this.controller.abort();
    this.controller = null;
    if (this.job?.state === "running") {
      this.job = await api.atlasCancel(this.job.id).catch(() => this.job);
      this.cells = [...this.job.cells];
    }
    this.setBusy(false, "Atlas cancelled.");
  }

  /** Draw the heat map of the chosen measure, the not-walking cells in grey and the boundary. */
  draw() {
    const node = $("plot-atlas");
    const size = plotFontSize();
    const layout = { margin: { l: 70, r: 20, t: 16, b: 50 }, font: { family: "system-ui, sans-serif", size },
      paper_bgcolor: "#FFFFFF", plot_bgcolor: "#FFFFFF", showlegend: false, annotations: [] };
    const job = this.job;
    if (!job) {
      layout.xaxis = { visible: false };
      layout.yaxis = { visible: false };
      layout.annotations.push(noteAnnotation("Run an atlas to map where the preset walks"));
      return draw(node, [], layout);
    }
    const measure = $("atlas-measure").value;
    const label = ATLAS_MEASURES.find(([key]) => key === measure)?.[1] ?? measure;
    const { z, text, fails } = atlasGrid(job, this.cells, measure);
    layout.xaxis = { title: { text: `${job.x.name} (${job.x.unit})` }, zeroline: false };
    layout.yaxis = { title: { text: `${job.y.name} (${job.y.unit})` }, zeroline: false };
    const common = { type: "heatmap", x: job.x.values, y: job.y.values, xgap: 1, ygap: 1 };
    const walking = measure === "walking";
    const traces = [
      { ...common, z: fails, colorscale: [[0, "#BBBBBB"], [1, "#BBBBBB"]], showscale: false, hoverinfo: "skip", meta: "fails" },
      { ...common, z, text, meta: "measure", hovertemplate: "%{text}<extra></extra>",
        colorscale: walking ? [[0, OKABE_ITO.vermillion], [1, OKABE_ITO.green]] : "Viridis",
        zmin: walking ? 0 : undefined, zmax: walking ? 1 : undefined,
        colorbar: { title: { text: label }, thickness: 12 } },
    ];
    if (job.boundary) {
      const line = boundaryLine(job.boundary);
      traces.push({ type: "scatter", mode: "lines", ...line, line: { color: OKABE_ITO.black, width: 3 },
        hoverinfo: "skip", meta: "boundary", name: "walkable boundary", connectgaps: false });
    }
    return draw(node, traces, layout);
  }

  /** A click on a cell opens it in the main view (call once the plot exists). */
  bindClicks() {
    $("plot-atlas").on?.("plotly_click", (event) => {
      const point = event.points?.find((p) => p.data.meta === "measure") ?? event.points?.[0];
      if (!this.job || !point || !Number.isFinite(point.x) || !Number.isFinite(point.y)) return;
      const opened = this.onOpen({ [this.job.x.name]: point.x, [this.job.y.name]: point.y });
      $("atlas-progress-text").textContent = opened ? `Opened ${this.job.x.name} ${fmt(point.x, 3)}, `
        + `${this.job.y.name} ${fmt(point.y, 3)} above.`
        : "That cell's parameters are not inputs of the main view: it cannot be opened there.";
    });
  }
}
