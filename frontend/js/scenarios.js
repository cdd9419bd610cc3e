// Pinned scenarios: up to four simulations kept beside the live one, overlaid on every cycle plot (Okabe–Ito
// colours, each with its own dash), listed with a remove button, and kept in the URL (one `pin` parameter
// each, holding that scenario's simulation inputs), so that a link reproduces the comparison.

import { api } from "./api.js";
import { $, el, fill } from "./dom.js";
import { OKABE_ITO } from "./palette.js";
import { lineTrace } from "./plot-base.js";
import { fromSearch, simulateBody, toSearch } from "./state.js";
import { traceLabels } from "./view.js";

export const MAX_PINS = 4;
/** One style per pin slot: the Okabe–Ito colours the live view leaves free, each with its own dash. */
export const PIN_STYLES = [
  { color: OKABE_ITO.orange, width: 2.5, dash: "dashdot" },
  { color: OKABE_ITO.skyBlue, width: 2.5, dash: "longdash" },
  { color: OKABE_ITO.green, width: 2.5, dash: "longdashdot" },
  { color: OKABE_ITO.yellow, width: 3, dash: "dot" },
];
/** The URL keys (state.js's) of a scenario's own simulation inputs; reference and hip are the page's. */
const PIN_KEYS = ["preset", "severity", "side", "sl", "vp", "hm", "sigma", "reading", "steps", "mod"];
/** The paper's Figure 5 (§4.4): polio against polio with stance-knee hyperextension, at the paper's severity. */
export const FIGURE5 = ["poliomyelitis", "poliomyelitis_hyperextension"];

/** A scenario's URL form: its simulation inputs as a query string. */
export function pinSearch(state) {
  const out = new URLSearchParams();
  for (const [key, value] of new URLSearchParams(toSearch(state))) if (PIN_KEYS.includes(key)) out.append(key, value);
  return out.toString();
}

/** The page state with a scenario's simulation inputs (from its URL form) in place of the live ones. */
export function pinState(search, pageState) {
  const p = fromSearch(search);
  return { ...pageState, preset: p.preset, severity: p.severity, side: p.side, gait: p.gait, maxSteps: p.maxSteps,
    custom: p.custom };
}

/** "Poliomyelitis 60 % — right leg": the scenario named by its inputs. */
export function scenarioLabel(state, presets) {
  return traceLabels(state, presets).pathological.replace(/^Model, /, "");
}

export class Scenarios {
  /**
   * @param {{getState: () => object, presets: Map, onChange: () => void, onOpen: (state: object) => void}} options
   *   onChange: the pins or their results changed (redraw, URL); onOpen: make a state the live one.
   */
  constructor({ getState, presets, onChange, onOpen }) {
    Object.assign(this, { getState, presets, onChange, onOpen });
    this.pins = []; // {search, state, label, style, result, error}
    $("pin").addEventListener("click", () => this.pin(this.getState()));
    $("figure5").addEventListener("click", () => this.figure5());
  }

  /** `&pin=…` for each pinned scenario (appended to the page's query string). */
  search() {
    const q = new URLSearchParams();
    for (const p of this.pins) q.append("pin", p.search);
    const text = q.toString();
    return text ? `&${text}` : "";
  }

  /** Pin the scenarios of a query string's `pin` parameters (at boot). */
  load(search) {
    for (const text of new URLSearchParams(search).getAll("pin").slice(0, MAX_PINS)) this.add(pinSearch(pinState(text, this.getState())));
    this.refresh();
  }

  add(search) {
    if (this.pins.length >= MAX_PINS || this.pins.some((p) => p.search === search)) return false;
    const used = new Set(this.pins.map((p) => p.style));
    this.pins.push({ search, style: PIN_STYLES.find((s) => !used.has(s)), result: null, error: null, key: null });
    return true;
  }

  /** Pin `state` (the live scenario) and simulate it. */
  pin(state) {
    if (this.add(pinSearch(state))) this.refresh();
    else this.say(this.pins.length >= MAX_PINS ? `At most ${MAX_PINS} pinned scenarios: remove one first.`
      : "This scenario is already pinned.");
  }

  remove(pin) {
    this.pins = this.pins.filter((p) => p !== pin);
    this.renderList();
    this.onChange();
  }

  say(text) {
    $("pin-note").textContent = text;
  }

  /** Simulate the pins whose request changed (new pins; the page's reference or hip changed), then redraw. */
  async refresh() {
    const page = this.getState();
    const stale = [];
    for (const p of this.pins) {
      p.state = pinState(p.search, page);
      p.label = scenarioLabel(p.state, this.presets);
      const key = JSON.stringify(simulateBody(p.state));
      if (p.key !== key) Object.assign(p, { key, result: null, error: null }) && stale.push(p);
    }
    if (!stale.length) return;
    this.renderList();
    this.onChange();
    await Promise.all(stale.map(async (p) => {
      const { key } = p;
      try {
        const result = await api.simulate(simulateBody(p.state));
        if (p.key === key) p.result = result;
      } catch (error) {
        if (p.key === key) p.error = error.message;
      }
    }));
    this.renderList();
    this.onChange();
  }

  renderList() {
    $("compare").dataset.pins = String(this.pins.length);
    $("pin").disabled = this.pins.length >= MAX_PINS;
    fill($("pin-list"), this.pins.map((p) => el("li", { class: "pin" },
      el("span", { class: "pin-name" }, p.label),
      p.error ? el("span", { class: "hint" }, ` — ${p.error}`) : null,
      !p.result && !p.error ? el("span", { class: "hint" }, " — simulating…") : null,
      p.result && !p.result.cycle ? el("span", { class: "hint" }, ` — no gait cycle (${p.result.status})`) : null,
      el("button", { type: "button", class: "small", onclick: () => this.onOpen(p.state),
        "aria-label": `Open ${p.label} as the live scenario` }, "Open"),
      el("button", { type: "button", class: "small", onclick: () => this.remove(p),
        "aria-label": `Remove ${p.label}` }, "Remove"))));
    this.say("");
  }

  /** The pins' curves on a cycle plot (decorator of cycle-plots.js). */
  decorate(spec, data) {
    for (const p of this.pins) {
      const leg = p.result?.cycle?.legs?.[p.state.side];
      if (leg) data.push(lineTrace(p.result.cycle.percent, leg[spec.key], `Pinned: ${p.label}`, p.style, "pin"));
    }
  }

  /** Legend entries of the pins. */
  legend() {
    return this.pins.map((p) => ({ kind: "pin", text: `Pinned: ${p.label}${p.result && !p.result.cycle ? " (no gait cycle)" : ""}`,
      style: p.style }));
  }

  /**
   * The paper's Figure 5: poliomyelitis live and poliomyelitis with hyperextension pinned, each at the
   * paper's 100 % where it walks, else at the largest severity that walks (POST /api/sweep's threshold, as
   * `pathogait reproduce` does), on the page's side; the moment plots show the knee and hip torques.
   */
  async figure5() {
    const page = this.getState();
    $("figure5").disabled = true;
    this.say("Figure 5: finding the severities that walk…");
    try {
      const severities = await Promise.all(FIGURE5.map(async (preset) => {
        const sweep = await api.sweep({ preset, severities: [100], side: page.side, max_steps: page.maxSteps,
          gait: { ...page.gait }, reference: page.reference, hip: page.hip });
        return sweep.points[0].walking ? 100 : sweep.threshold.walkable_up_to_pct;
      }));
      const [polio, hyper] = FIGURE5.map((preset, i) => ({ ...page, preset, severity: severities[i] ?? 0,
        custom: [] }));
      this.pins = [];
      this.add(pinSearch(hyper));
      this.onOpen(polio);
      await this.refresh();
      const note = severities.some((s) => s !== 100) ? " (the model does not walk at the paper's 100 %: each "
        + "preset at the largest severity that walks)" : "";
      this.say(`Figure 5: ${scenarioLabel(polio, this.presets)} against ${scenarioLabel(hyper, this.presets)}${note}.`);
      $("moments-h").scrollIntoView({ behavior: "smooth" });
    } catch (error) {
      this.say(`Figure 5 could not be prepared: ${error.message}`);
    } finally {
      $("figure5").disabled = false;
    }
  }
}
