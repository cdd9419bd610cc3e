// The control panel: ranges and options from GET /api/meta, presets and references from the API, the form
// read into and written from the state.

import { CustomEditor } from "./custom-editor.js";
import { $, el, fill } from "./dom.js";
import { bounds, meta } from "./meta.js";
import { PHASE_TIMINGS, defaults, gaitFields } from "./state.js";

const CONDITION = { very_slow: "very slow", slow: "slow", free: "free speed", fast: "fast", very_fast: "very fast" };

export class Controls {
  /**
   * @param {(what: "simulate"|"view"|"invalid", options: {immediate: boolean}) => void} onChange
   * @param {(joint, action, side) => number|null} capFor  a torque cap that changes nothing yet (N·m)
   */
  constructor(onChange, capFor) {
    this.onChange = onChange;
    this.presets = new Map();
    this.references = new Map();
    this.custom = new CustomEditor(() => this.simulate(true), capFor);
    this.buildInputs();
    this.bind();
  }

  /** The model-assumption inputs (model-options.js), once the server's schema is known. */
  setModel(model) {
    this.model = model;
  }

  /** Ask for a simulation if every input is valid; otherwise say which are not and send nothing. */
  simulate(immediate) {
    this.onChange(this.valid() ? "simulate" : "invalid", { immediate });
  }

  /** The inputs whose ranges, steps and options are the API's. */
  buildInputs() {
    fill($("gait-inputs"), gaitFields().map((f) => el("div", { class: "field" },
      el("label", { for: `gait-${f.name}` }, `${f.label} (${f.unit})`),
      el("input", { id: `gait-${f.name}`, type: "number", ...bounds(f), required: true, "data-gait": f.name,
        title: f.description }))));
    for (const [name, value] of Object.entries(bounds(meta.max_steps))) $("max-steps").setAttribute(name, value);
    $("max-steps").labels[0].textContent = meta.max_steps.label;
    for (const [name, value] of Object.entries(bounds(meta.severity))) $("severity").setAttribute(name, value);
    const paper = meta.paper_severity_pct;
    fill($("severity-ticks"), [meta.severity.min, paper / 2, paper].map((value) => el("option", { value })));
    const options = (id, choices) => fill($(id), choices.map((c) => el("option", { value: c.value }, c.label)));
    options("side", meta.sides);
    options("hip", meta.hip_options);
    options("reading", meta.step_length_readings);
    const timing = { standard: `human timing (toe-off ${meta.human_toe_off_pct} %)`, model: "the model's own timing" };
    options("phases", PHASE_TIMINGS.map((value) => ({ value, label: timing[value] })));
  }

  bind() {
    const simulate = (immediate) => () => this.simulate(immediate);
    $("preset").addEventListener("change", () => {
      const preset = this.presets.get($("preset").value);
      const severity = preset?.default_severity_pct ?? meta.severity.default;
      if (preset) $("severity").value = String(Math.min(severity, preset.max_severity_pct));
      this.describePreset();
      simulate(true)();
    });
    $("severity").addEventListener("input", () => { this.showSeverity(); simulate(false)(); });
    $("severity").addEventListener("change", simulate(true));
    $("reference").addEventListener("change", () => { this.describeReference(); simulate(true)(); });
    for (const id of ["side", "hip", "reading", "max-steps"]) $(id).addEventListener("change", simulate(true));
    for (const input of $("gait-inputs").querySelectorAll("input")) input.addEventListener("change", simulate(true));
    for (const id of ["phases", "other-leg", "heat-unit", "show-grf", "show-timeline"]) {
      $(id).addEventListener("change", () => this.onChange("view", { immediate: true }));
    }
  }

  /** Fill the preset and reference selects from GET /api/presets and /api/references. */
  setOptions(presets, references) {
    for (const p of presets) this.presets.set(p.name, p);
    fill($("preset"), presets.map((p) => el("option", { value: p.name }, p.title)));
    for (const r of references) this.references.set(r.id, r);
    const group = (name, label) => el("optgroup", { label }, references.filter((r) => r.group === name).map((r) =>
      el("option", { value: r.id }, name === "children"
        ? `Children, ${CONDITION[r.condition] || r.condition.replaceAll("_", " ")} (${r.title.match(/\(([^)]+)\)$/)?.[1] || r.id})`
        : r.title)));
    const groups = [...new Set(references.map((r) => r.group))];
    fill($("reference"), groups.map((g) => group(g, g === "children" ? "Children, by walking speed" : "Adults")));
  }

  /** Whether every number input is in range; each one that is not is named in the form's message. */
  valid() {
    const inputs = [...document.querySelectorAll("#controls input[type=number]")];
    const problems = [];
    for (const input of inputs) {
      const good = input.checkValidity() && input.value !== "";
      input.setAttribute("aria-invalid", String(!good));
      if (good) continue;
      const label = (input.labels?.[0]?.textContent || input.getAttribute("aria-label") || input.id).trim();
      const range = `between ${input.min} and ${input.max}`;
      problems.push(`${label} must be ${input.value === "" ? "given, " : ""}${range}`);
    }
    $("form-error").textContent = problems.length ? `Not simulated, out of range: ${problems.join("; ")}.` : "";
    return !problems.length;
  }

  showSeverity() {
    const preset = this.presets.get($("preset").value);
    const value = Number($("severity").value);
    const paper = meta.paper_severity_pct;
    const normal = !preset || preset.name === "normal";
    $("severity-out").textContent = normal ? "not used" : `${value} %`;
    $("severity").setAttribute("aria-valuetext", normal ? "not used for the normal gait"
      : `${value} percent${value === paper ? ", the paper's case" : ""}`);
    $("severity").disabled = normal;
    $("severity-note").textContent = normal ? "No severity for the normal gait."
      : `${meta.severity.min} % = normal, ${paper} % = the paper's case, `
        + `up to ${Math.floor(preset.max_severity_pct)} % (total loss).`;
  }

  describePreset() {
    const preset = this.presets.get($("preset").value);
    if (!preset) return;
    $("severity").max = String(Math.floor(preset.max_severity_pct));
    $("preset-description").textContent = preset.description;
    $("preset-paper").textContent = `Ephanov & Hurmuzlu (2001) ${preset.paper_section}. `
      + `At ${meta.paper_severity_pct} %: ${preset.parameters}.`;
    const oneSided = preset.affected_side === "one";
    $("side-label").textContent = oneSided ? "Affected side" : "Leg shown";
    $("side-note").textContent = oneSided ? "The weak leg; its gait cycle is plotted."
      : "Both legs are affected alike; this leg's gait cycle is plotted.";
    this.showSeverity();
  }

  describeReference() {
    const ref = this.references.get($("reference").value);
    const thigh = ref?.hip?.includes("thigh_inclination");
    $("hip").disabled = !thigh;
    if (!thigh) $("hip").value = "flexion";
    $("reference-info").textContent = ref ? `${ref.population}; n = ${ref.n}.` : "";
  }

  /** The state the form shows (`base` supplies what the form does not hold). */
  read(base) {
    const gait = { ...base.gait, step_length_reading: $("reading").value };
    for (const input of $("gait-inputs").querySelectorAll("input")) gait[input.dataset.gait] = Number(input.value);
    return {
      ...base,
      preset: $("preset").value,
      severity: Number($("severity").value),
      side: $("side").value,
      reference: $("reference").value,
      hip: $("hip").value,
      phases: $("phases").value,
      otherLeg: $("other-leg").checked,
      showGrf: $("show-grf").checked,
      showTimeline: $("show-timeline").checked,
      heatUnit: $("heat-unit").value,
      gait,
      maxSteps: Number($("max-steps").value),
      custom: this.custom.get(),
      model: this.model ? this.model.read() : base.model,
    };
  }

  /** Show `state` in the form (unknown preset or reference ids fall back to the first option). */
  write(state) {
    const pick = (id, value) => {
      const node = $(id);
      node.value = value;
      if (node.value !== String(value) && node.options.length) node.selectedIndex = 0;
    };
    pick("preset", state.preset);
    this.describePreset();
    $("severity").value = String(state.severity);
    pick("side", state.side);
    pick("reference", state.reference);
    pick("hip", state.hip);
    this.describeReference();
    pick("phases", state.phases);
    pick("heat-unit", state.heatUnit);
    $("other-leg").checked = state.otherLeg;
    $("show-grf").checked = state.showGrf;
    $("show-timeline").checked = state.showTimeline;
    for (const input of $("gait-inputs").querySelectorAll("input")) input.value = String(state.gait[input.dataset.gait]);
    pick("reading", state.gait.step_length_reading);
    $("max-steps").value = String(state.maxSteps);
    this.custom.set(state.custom);
    this.model?.write(state.model);
    this.showSeverity();
    const changed = state.custom.length || Object.keys(state.model).length
      || JSON.stringify(state.gait) !== JSON.stringify(defaults().gait);
    if (changed) $("advanced").open = true;
  }
}
