// Bootstrap: load presets and references, restore the state from the URL, wire the controls to the
// simulation runner and the views.

import { api } from "./api.js";
import { Controls } from "./controls.js";
import { buildPlotCards, plotTitle } from "./cycle-plots.js";
import { $ } from "./dom.js";
import { downloadCSV, downloadJSON, downloadPNG } from "./downloads.js";
import { resizeAll } from "./plot-base.js";
import { LatestRunner } from "./latest.js";
import { referenceCurves } from "./reference.js";
import { fromSearch, normalBody, simulateBody, toSearch } from "./state.js";
import { renderError } from "./status.js";
import { StickFigure } from "./stick-figure.js";
import { SweepView } from "./sweep-view.js";
import { renderEmpty, renderResult, traceLabels } from "./view.js";

const page = {
  state: fromSearch(location.search),
  result: null,
  presets: new Map(),
  normals: new Map(), // normalBody JSON → cycle legs of the model's normal gait
  timings: [], // ms from a request (e.g. slider release) to the plots drawn
  warming: false, // the server said "warming" at start-up and no result has come yet
};
let controls;
let stick;
let sweep;
let busySince = 0;
let busyTimer = null;

// For tests and the curious: the state, the last result and the measured timings.
window.pathogait = page;

function syncURL() {
  const search = `?${toSearch(page.state)}`;
  if (search !== location.search) history.replaceState(null, "", search);
}

function setBusy(busy) {
  document.body.dataset.busy = String(busy);
  $("busy").classList.toggle("active", busy);
  $("plots").classList.toggle("stale", busy);
  clearInterval(busyTimer);
  if (!busy) {
    $("busy-text").textContent = page.result ? "Up to date" : "Idle";
    return;
  }
  busySince = performance.now();
  const tick = () => {
    const what = page.warming ? "Preparing the simulator (first start only)…" : "Simulating…";
    $("busy-text").textContent = `${what} ${((performance.now() - busySince) / 1000).toFixed(0)} s`;
  };
  tick();
  busyTimer = setInterval(tick, 500);
}

/** The model's normal gait for the state's gait parameters, when the simulation itself has no cycle. */
async function fetchNormal(state, signal) {
  const key = JSON.stringify(normalBody(state));
  if (!page.normals.has(key)) {
    const normal = await api.simulate(normalBody(state), signal);
    page.normals.set(key, normal.cycle?.legs || null);
  }
  return page.normals.get(key);
}

function rememberNormal(state, result) {
  if (result.cycle?.normal) page.normals.set(JSON.stringify(normalBody(state)), result.cycle.normal);
}

const normalOf = (state) => page.normals.get(JSON.stringify(normalBody(state)));

/** Reference curves of the state, or null if the server cannot give them. */
const refsOf = (state) => referenceCurves(state.reference, state.hip).catch(() => null);

async function show(result, state, info) {
  const receivedAt = performance.now();
  page.result = result;
  page.warming = false;
  rememberNormal(state, result);
  const normal = result.cycle ? null : normalOf(state);
  const refs = result.reference_curves ? null : await refsOf(state);
  if (page.result !== result) return;
  await renderResult(result, state, page.presets, stick, { normalCycle: normal ?? null, refs });
  const now = performance.now();
  const ms = now - info.requestedAt;
  page.timings.push({ ms, serverMs: receivedAt - info.requestedAt, drawMs: now - receivedAt,
    preset: state.preset, severity: state.severity, status: result.status });
  document.body.dataset.renders = String(Number(document.body.dataset.renders) + 1);
  document.body.dataset.lastMs = ms.toFixed(0);
  if (!result.cycle && normal === undefined) fillInNormal(result, state);
}

/** Fetch the normal gait in the background and redraw if the result is still the one shown. */
async function fillInNormal(result, state) {
  try {
    const normal = await fetchNormal(state);
    if (page.result !== result || !normal) return;
    const refs = result.reference_curves ? null : await refsOf(state);
    await renderResult(result, state, page.presets, stick, { normalCycle: normal, refs });
  } catch {
    // the normal gait is context only; the status banner already says what happened
  }
}

const runner = new LatestRunner({
  run: (state, signal) => api.simulate(simulateBody(state), signal),
  onResult: (result, state, info) => show(result, state, info),
  onError: (error) => {
    renderError($("status"), error);
    if (error.field) markField(error.field);
  },
  onBusy: setBusy,
});

/** Point at the input an API error names (gait.speed → #gait-speed, pathology.severity → #severity). */
function markField(field) {
  const id = field.startsWith("gait.") ? `gait-${field.slice(5)}` : field.split(".").pop();
  const node = $(id) || (field === "max_steps" ? $("max-steps") : null);
  node?.setAttribute("aria-invalid", "true");
}

/** An input changed: "simulate" (a new request), "view" (redraw the result shown) or "url" (state only). */
function onControlChange(what, { immediate }) {
  page.state = { ...controls.read(page.state), sweep: sweep.inputs() };
  sweep.setMax(page.presets.get(page.state.preset)?.max_severity_pct ?? 100);
  syncURL();
  if (what === "simulate") runner.schedule(page.state, { immediate });
  else if (what === "view" && page.result) redraw();
}

/** Redraw the result shown (a display-only input changed). */
async function redraw() {
  const result = page.result;
  const refs = result.reference_curves ? null : await refsOf(page.state);
  await renderResult(result, page.state, page.presets, stick, { normalCycle: normalOf(page.state) ?? null, refs });
}

function bindButtons() {
  $("cancel").addEventListener("click", () => {
    runner.cancel();
    $("busy-text").textContent = page.result ? "Cancelled: the previous result is shown" : "Cancelled";
  });
  $("download-json").addEventListener("click",
    () => page.result && downloadJSON(page.state).catch((e) => renderError($("status"), e)));
  $("download-csv").addEventListener("click", () => downloadCSV(page.state).catch((e) => renderError($("status"), e)));
  $("copy-link").addEventListener("click", async () => {
    try {
      await navigator.clipboard.writeText(location.href);
      $("copy-link").textContent = "Link copied";
    } catch {
      window.prompt("Copy this link:", location.href);
    }
    setTimeout(() => { $("copy-link").textContent = "Copy link"; }, 2000);
  });
  $("projector").addEventListener("click", () => {
    page.state = { ...page.state, projector: !page.state.projector };
    applyProjector();
    syncURL();
    onControlChange("view", { immediate: true });
    sweep.draw();
    requestAnimationFrame(resizeAll);
  });
  const label = () => traceLabels(page.state, page.presets).pathological;
  const png = (node, title, what) => downloadPNG(page.state, node, `${title} — ${label()}`, what);
  $("png-heatmap").addEventListener("click", () => png($("plot-heatmap"), "Deviation per Rancho phase", "heatmap"));
  $("png-sweep-gps").addEventListener("click", () => png($("plot-sweep-gps"), "Sagittal GPS vs severity", "sweep_gps"));
  $("png-sweep-effort").addEventListener("click", () =>
    png($("plot-sweep-effort"), "Control effort vs severity", "sweep_effort"));
  return (spec) => png($(`plot-${spec.id}`), plotTitle(spec, page.state), spec.id);
}

function applyProjector() {
  document.documentElement.classList.toggle("projector", page.state.projector);
  $("projector").setAttribute("aria-pressed", String(page.state.projector));
}

async function boot() {
  buildPlotCards(bindButtons());
  controls = new Controls(onControlChange);
  stick = new StickFigure();
  sweep = new SweepView({
    getState: () => page.state,
    onOpen: (severity) => {
      page.state = { ...page.state, severity };
      controls.write(page.state);
      onControlChange("simulate", { immediate: true });
      $("plots").scrollIntoView({ behavior: "smooth" });
    },
    onInputs: () => onControlChange("url", { immediate: true }),
  });
  applyProjector();
  let presets;
  let references;
  let health;
  try {
    [presets, references, health] = await Promise.all([api.presets(), api.references(), api.health()]);
  } catch (error) {
    renderError($("status"), error);
    return;
  }
  for (const p of presets) page.presets.set(p.name, p);
  controls.setOptions(presets, references);
  controls.write(page.state);
  page.state = { ...controls.read(page.state), sweep: page.state.sweep };
  const maxSeverity = page.presets.get(page.state.preset)?.max_severity_pct ?? 100;
  sweep.setInputs(page.state.sweep, maxSeverity);
  sweep.ran = page.state.sweep.run;
  sweep.concurrency = Math.max(1, Math.min(4, health.workers || 2));
  page.warming = health.status === "warming"; // the server builds its compiled kernels: the first answer waits
  await sweep.draw();
  sweep.bindClicks();
  syncURL();
  await renderEmpty(page.state, page.presets, "Simulating…", await refsOf(page.state));
  runner.schedule(page.state, { immediate: true });
  if (page.state.sweep.run) sweep.run();
}

boot();
