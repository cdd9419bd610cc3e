// The page's boot sequence and wiring: load what the API accepts (GET /api/meta), presets and references,
// restore the state from the URL, wire the controls to the simulation runner and the views, draw each newest
// result, and keep the URL and the history following the state.

import { renderAbout } from "./about.js";
import { api } from "./api.js";
import { atlasFromSearch, stateAtCell, withAtlas } from "./atlas-state.js";
import { AtlasView } from "./atlas.js";
import { Controls } from "./controls.js";
import { addPlotDecorator, buildPlotCards } from "./cycle-plots.js";
import { $ } from "./dom.js";
import { inputName, inputOfField } from "./error-input.js";
import { bindExportButtons } from "./export-buttons.js";
import { FitView } from "./fit-view.js";
import { LatestRunner } from "./latest.js";
import { MeasuredGait } from "./measured.js";
import { meta, setMeta } from "./meta.js";
import { ModelOptions, modelSchema } from "./model-options.js";
import { MomentRange } from "./moment-range.js";
import { NormalGait } from "./normal-gait.js";
import { drawnInView, resizeAll } from "./plot-base.js";
import { renderPrintInputs } from "./print-sheet.js";
import { referenceCurves } from "./reference.js";
import { renderComparison } from "./scenario-summary.js";
import { Scenarios } from "./scenarios.js";
import { watchOverflow } from "./scroll-hint.js";
import { markOutdated } from "./stale.js";
import { defaults, fromSearch, simulateBody, simulationKey, toSearch } from "./state.js";
import { renderError } from "./status.js";
import { StickFigure } from "./stick-figure.js";
import { SweepView } from "./sweep-view.js";
import { renderEmpty, renderResult, traceLabels } from "./view.js";
import { WaitIndicator } from "./wait-indicator.js";

const normalGait = new NormalGait();
const page = {
  state: null, // from the URL once GET /api/meta has answered
  result: null,
  shown: null, // {key, label} of the result drawn: its simulation inputs and its name
  presets: new Map(),
  normals: normalGait.cycles, // normalBody JSON → cycle legs of the model's normal gait
  normalResults: normalGait.analyses, // normalBody JSON → the normal gait's analysis
  timings: [], // ms from a request (e.g. slider release) to every plot drawn; visibleMs: those in the window
  warming: false, // the server said "warming" at start-up and no result has come yet
  booted: false, // every part of the state (controls, sweep, atlas, scenarios) is read from the URL
};
let controls;
let stick;
let sweep;
let atlas;
// pinned scenarios and the measured gait: with the moment range, the decorators of the cycle plots
let scenarios;
let measured;

// For tests and the curious: the state, the last result and the measured timings.
window.pathogait = page;

let restoring = false; // a Back/Forward navigation is being applied: no new history entries

/** The URL follows the state; a deliberate change (`push`) is a history entry of its own, so Back undoes it. */
function syncURL(push = false) {
  const search = `?${withAtlas(toSearch(page.state), page.state.atlas)}${scenarios ? scenarios.search() : ""}`;
  if (search === location.search || restoring) return;
  if (push) history.pushState(null, "", search);
  else history.replaceState(null, "", search);
}

const wait = new WaitIndicator({
  waiting: () => (page.warming ? "Preparing the simulator (first start only)…" : "Simulating…"),
  idle: () => (page.result ? "Up to date" : "Idle"),
});

/** Reference curves of the state, or null if the server cannot give them. */
const refsOf = (state) => referenceCurves(state.reference, state.hip).catch(() => null);

/** Draw the runner's newest answer (`result` of `state`) and record the time from its request to every plot drawn. */
async function show(result, state, info) {
  const receivedAt = performance.now();
  wait.answered();
  page.result = result;
  page.shown = { key: simulationKey(state), label: traceLabels(state, page.presets).pathological };
  markOutdated(null);
  page.warming = false;
  normalGait.remember(state, result);
  const normal = result.cycle ? null : normalGait.cycle(state);
  const refs = result.reference_curves ? null : await refsOf(state);
  if (page.result !== result) return;
  const drawn = renderResult(result, state, page.presets, stick, { normalCycle: normal ?? null, refs });
  await drawnInView();
  const visibleMs = performance.now() - info.requestedAt;
  await drawn;
  await drawComparison();
  const now = performance.now();
  const ms = now - info.requestedAt;
  page.timings.push({ ms, visibleMs, serverMs: receivedAt - info.requestedAt, drawMs: now - receivedAt,
    preset: state.preset, severity: state.severity, status: result.status });
  document.body.dataset.renders = String(Number(document.body.dataset.renders) + 1);
  document.body.dataset.lastMs = ms.toFixed(0);
  if (!result.cycle && normal === undefined) fillInNormal(result, state);
  refreshAbout();
}

/** Fill "About the model" with the numbers of the normal gait, when it is open. */
async function refreshAbout() {
  if (!$("about").open) return;
  const state = page.state;
  const isNormal = page.result && state.preset === "normal" && !state.custom.length;
  let normal = null;
  try {
    normal = isNormal ? page.result : await normalGait.analysis(state);
  } catch {
    // the panel then says that its numbers are not available
  }
  if (page.state === state) renderAbout($("about-body"), normal);
}

/** Fetch the normal gait in the background and redraw if the result is still the one shown. */
async function fillInNormal(result, state) {
  try {
    const normal = await normalGait.fetchCycle(state);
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
    const input = error.field ? inputOfField(error.field) : null;
    input?.setAttribute("aria-invalid", "true");
    renderError($("status"), error, input ? inputName(input) : null);
    markOutdated("the current inputs could not be simulated (see the message above)", page.shown?.label);
  },
  onBusy: (busy) => wait.set(busy),
});

/**
 * An input changed: "simulate" (a new request), "view" (redraw the result shown), "url" (state only) or
 * "invalid" (a field out of range: nothing sent, the result shown is outdated). `immediate` marks a
 * deliberate change (a select, a slider release), which gets its own history entry.
 */
function onControlChange(what, { immediate }) {
  if (what === "invalid") {
    if (page.shown) {
      markOutdated("the current inputs have a field out of range and were not simulated", page.shown.label);
    }
    return;
  }
  page.state = { ...controls.read(page.state), sweep: sweep.inputs() };
  sweep.setMax(maxSeverity(page.state));
  sweep.follow(page.state);
  page.state = { ...page.state, sweep: sweep.inputs() };
  if (immediate) syncURL(true);
  if (what === "simulate") {
    runner.schedule(page.state, { immediate });
    scenarios?.refresh();
    measured?.refresh();
  }
  else if (what === "view" && page.result) redraw();
}

/** A torque cap (N·m) that changes nothing yet: the largest moment of that muscle group in the model's normal
 * gait shown (moments are extensor-positive), rounded up; null without a normal gait cycle. */
function neutralCap(joint, action, side) {
  const normal = page.result?.cycle?.normal?.[side] || normalGait.cycle(page.state)?.[side];
  const moment = normal?.[`${joint}_moment_nm`];
  if (!moment) return null;
  const sign = action === "extensor" ? 1 : -1;
  return Math.ceil(Math.max(0, ...moment.map((m) => sign * m)));
}

/** `state` written into the controls and read back from them (as they hold it), with its sweep inputs. */
function throughControls(state) {
  controls.write(state);
  return { ...controls.read(state), sweep: state.sweep };
}

/** Back or Forward: show the controls of that history entry (each deliberate change is one). The atlas inputs and
 * the pinned scenarios are not history steps: they stay as the page has them, and the URL says so again. */
function onPopState() {
  restoring = true;
  try {
    page.state = { ...throughControls(fromSearch(location.search)), atlas: page.state.atlas };
    sweep.setInputs(page.state.sweep, maxSeverity(page.state));
    sweep.follow(page.state);
    applyProjector();
  } finally {
    restoring = false;
  }
  syncURL();
  if (page.shown?.key !== simulationKey(page.state)) runner.schedule(page.state, { immediate: true });
  else if (page.result) redraw();
}

/** Redraw the result shown (a display-only input changed). */
async function redraw() {
  const result = page.result;
  const refs = result.reference_curves ? null : await refsOf(page.state);
  await renderResult(result, page.state, page.presets, stick, { normalCycle: normalGait.cycle(page.state) ?? null, refs });
  await drawComparison();
}

/** The side-by-side summary and the case sheet's inputs, for the result shown, the pins and the measured gait. */
function drawComparison() {
  renderPrintInputs(page.state, page.presets, scenarios.pins, measured.gait, page.result?.reference_curves?.title);
  return renderComparison({ result: page.result }, scenarios.pins, measured.gait, page.state.heatUnit);
}

/** A pin, the measured gait or the moment range changed: URL, plots and summary again. */
function onCompareChange() {
  syncURL();
  if (page.result) redraw();
}

/** Make `state` the live scenario (a sweep point, a pinned scenario, a row of the fit, an atlas cell) and simulate
 * it. */
function openState(state) {
  page.state = { ...page.state, ...state };
  controls.write(page.state);
  onControlChange("simulate", { immediate: true });
  $("plots").scrollIntoView({ behavior: "smooth" });
}

/** The cancel and projector buttons, the About panel opening and the window resizing. */
function bindButtons() {
  $("cancel").addEventListener("click", () => {
    runner.cancel();
    $("busy-text").textContent = page.result ? "Cancelled: the previous result is shown" : "Cancelled";
    if (page.shown && page.shown.key !== simulationKey(page.state)) {
      markOutdated("the simulation of the current inputs was cancelled", page.shown.label);
    }
  });
  let resizing = null; // heat-map numbers and phase labels depend on the plots' width
  window.addEventListener("resize", () => {
    clearTimeout(resizing);
    resizing = setTimeout(() => page.result && redraw(), 250);
  });
  $("about").addEventListener("toggle", refreshAbout);
  $("projector").addEventListener("click", () => {
    page.state = { ...page.state, projector: !page.state.projector };
    applyProjector();
    syncURL(true);
    onControlChange("view", { immediate: true });
    sweep.draw();
    requestAnimationFrame(resizeAll);
  });
}

function applyProjector() {
  document.documentElement.classList.toggle("projector", page.state.projector);
  $("projector").setAttribute("aria-pressed", String(page.state.projector));
}

/** The largest severity of the state's preset. */
const maxSeverity = (state) => page.presets.get(state.preset)?.max_severity_pct ?? meta.severity.max;

async function boot() {
  bindButtons();
  buildPlotCards(bindExportButtons({ getState: () => page.state, hasResult: () => Boolean(page.result),
    presets: page.presets }));
  let presets;
  let references;
  let health;
  try {
    let accepted;
    [accepted, presets, references, health] = await Promise.all([api.meta(), api.presets(), api.references(),
      api.health()]);
    setMeta(accepted);
  } catch (error) {
    renderError($("status"), error);
    return;
  }
  page.state = fromSearch(location.search);
  controls = new Controls(onControlChange, neutralCap);
  stick = new StickFigure();
  sweep = new SweepView({
    getState: () => page.state,
    onOpen: (state) => openState({ severity: state.severity, custom: state.custom }),
    onInputs: () => onControlChange("url", { immediate: true }),
  });
  applyProjector();
  for (const p of presets) page.presets.set(p.name, p);
  scenarios = new Scenarios({ getState: () => page.state, presets: page.presets, onChange: onCompareChange,
    onOpen: openState });
  measured = new MeasuredGait({ getState: () => page.state, onChange: onCompareChange });
  new FitView({ measured, getState: () => page.state, onOpen: openState });
  for (const decorator of [scenarios, measured, new MomentRange(onCompareChange)]) addPlotDecorator(decorator);
  window.matchMedia("print").addEventListener("change", () => requestAnimationFrame(resizeAll));
  controls.setOptions(presets, references);
  const modelFields = await modelSchema();
  controls.setModel(new ModelOptions(modelFields, () => controls.simulate(true)));
  if (!modelFields) page.state = { ...page.state, model: {} }; // this server takes none: never send them
  page.state = throughControls(page.state);
  // on a phone the comparison inputs fold away (unless set), so that the plots follow the slider closely
  const standard = defaults();
  const comparing = ["reference", "hip", "phases", "otherLeg"].some((k) => page.state[k] !== standard[k]);
  if (matchMedia("(max-width: 600px)").matches && !comparing) $("comparison").open = false;
  sweep.setInputs(page.state.sweep, maxSeverity(page.state));
  sweep.ran = page.state.sweep.run;
  sweep.concurrency = Math.max(1, Math.min(4, health.workers || 2));
  page.warming = health.status === "warming"; // the server builds its compiled kernels: the first answer waits
  await sweep.draw();
  sweep.bindClicks();
  atlas = new AtlasView({
    getState: () => page.state,
    onOpen: (values) => {
      const next = stateAtCell(page.state, values);
      if (next) openState(next);
      return Boolean(next);
    },
    onInputs: () => {
      page.state = { ...page.state, atlas: atlas.inputs() };
      onControlChange("url", { immediate: true });
    },
  });
  page.state = { ...page.state, atlas: atlasFromSearch(location.search) };
  await atlas.setAxes(page.state.preset);
  atlas.setInputs(page.state.atlas);
  await atlas.draw();
  atlas.bindClicks();
  scenarios.load(location.search);
  syncURL();
  page.booted = true;
  window.addEventListener("popstate", onPopState);
  watchOverflow(document.querySelectorAll(".card"));
  await renderEmpty(page.state, page.presets, "Simulating…", await refsOf(page.state));
  runner.schedule(page.state, { immediate: true });
  if (page.state.sweep.run) sweep.run();
  if (page.state.atlas.run) atlas.run();
}

boot();
