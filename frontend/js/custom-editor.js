// The editor of custom muscle modifiers: one row per (joint, action, side) weakness or saturation.

import { $, el, fill } from "./dom.js";
import { ACTIONS, JOINTS, SIDES } from "./state.js";

const KINDS = { strength: "strength kept (0–1)", max_torque_nm: "torque cap (N·m)" };
const MAX_ROWS = 12;

function select(name, options, value, label) {
  return el("select", { "data-field": name, "aria-label": label },
    Object.entries(options).map(([v, text]) => el("option", { value: v, selected: v === value }, text)));
}

const asOptions = (list) => Object.fromEntries(list.map((v) => [v, v]));

export class CustomEditor {
  /** @param {(rows) => void} onChange  called with the valid modifiers after an edit */
  constructor(onChange) {
    this.list = $("custom-list");
    this.onChange = onChange;
    $("custom-add").addEventListener("click", () => {
      this.set([...this.get(), { joint: "hip", action: "extensor", side: "right", kind: "strength", value: 0.5 }]);
      this.list.lastElementChild?.querySelector("select")?.focus();
      this.onChange(this.get());
    });
  }

  row(m, index) {
    const n = index + 1;
    const value = el("input", {
      type: "number", "data-field": "value", value: String(m.value), min: "0",
      max: m.kind === "strength" ? "1" : "1000", step: m.kind === "strength" ? "0.05" : "1",
      "aria-label": `Modifier ${n} value`, required: true,
    });
    const remove = el("button", { type: "button", class: "small", "aria-label": `Remove modifier ${n}`,
      onclick: () => { this.set(this.get().filter((_, i) => i !== index)); this.onChange(this.get()); } }, "✕");
    const row = el("div", { class: "custom-row", role: "group", "aria-label": `Modifier ${n}` },
      select("joint", asOptions(JOINTS), m.joint, `Modifier ${n} joint`),
      select("action", asOptions(ACTIONS), m.action, `Modifier ${n} muscle action`),
      select("side", asOptions(SIDES), m.side, `Modifier ${n} side`),
      select("kind", KINDS, m.kind, `Modifier ${n} kind`),
      value, remove);
    row.addEventListener("change", (event) => {
      if (event.target.dataset.field === "kind") {
        const strength = event.target.value === "strength";
        value.max = strength ? "1" : "1000";
        value.step = strength ? "0.05" : "1";
      }
      if (this.valid()) this.onChange(this.get());
    });
    return row;
  }

  /** The rows as modifiers {joint, action, side, kind, value}. */
  get() {
    return [...this.list.querySelectorAll(".custom-row")].map((row) => {
      const field = (name) => row.querySelector(`[data-field="${name}"]`);
      return { joint: field("joint").value, action: field("action").value, side: field("side").value,
        kind: field("kind").value, value: Number(field("value").value) };
    });
  }

  valid() {
    return [...this.list.querySelectorAll("input")].every((input) => {
      const ok = input.checkValidity() && input.value !== "";
      input.setAttribute("aria-invalid", String(!ok));
      return ok;
    });
  }

  set(modifiers) {
    fill(this.list, modifiers.slice(0, MAX_ROWS).map((m, i) => this.row(m, i)));
    $("custom-add").disabled = modifiers.length >= MAX_ROWS;
    $("custom-count").textContent = modifiers.length ? ` (${modifiers.length})` : "";
  }
}
