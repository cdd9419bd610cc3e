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
  /**
   * @param {() => void} onChange  called after every edit (the form validates)
   * @param {(joint, action, side) => number|null} capFor  a torque cap that changes nothing yet (N·m)
   */
  constructor(onChange, capFor) {
    this.list = $("custom-list");
    this.onChange = onChange;
    this.capFor = capFor;
    $("custom-add").addEventListener("click", () => {
      // a new modifier starts neutral (all strength kept): the user then weakens what they mean to
      this.set([...this.get(), { joint: "hip", action: "extensor", side: "right", kind: "strength", value: 1 }]);
      this.list.lastElementChild?.querySelector("select")?.focus();
      this.onChange();
    });
  }

  /** A value that leaves the muscle as it is: all strength kept, or a cap at its normal-gait peak. */
  neutral(kind, joint, action, side) {
    if (kind === "strength") return "1";
    const cap = this.capFor(joint, action, side);
    return cap === null ? "" : String(cap);
  }

  row(m, index) {
    const n = index + 1;
    const value = el("input", {
      type: "number", "data-field": "value", value: String(m.value), min: "0",
      max: m.kind === "strength" ? "1" : "1000", step: m.kind === "strength" ? "0.05" : "1",
      "aria-label": `Modifier ${n} value`, required: true,
    });
    const remove = el("button", { type: "button", class: "small", "aria-label": `Remove modifier ${n}`,
      onclick: () => {
        this.set(this.get().filter((_, i) => i !== index));
        // keep the focus here: the row now in this place, else the one before, else the Add button
        const rows = this.list.querySelectorAll(".custom-row button");
        (rows[index] || rows[index - 1] || $("custom-add")).focus();
        this.onChange();
      } }, "✕");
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
        const m = this.get()[index];
        value.value = this.neutral(m.kind, m.joint, m.action, m.side);
      }
      this.onChange();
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

  set(modifiers) {
    fill(this.list, modifiers.slice(0, MAX_ROWS).map((m, i) => this.row(m, i)));
    $("custom-add").disabled = modifiers.length >= MAX_ROWS;
    $("custom-count").textContent = modifiers.length ? ` (${modifiers.length})` : "";
  }
}
