// The editor of custom muscle modifiers: one row per (joint, action, side) weakness or saturation.
// Vocabularies, value ranges and the number of rows are those of GET /api/meta.

import { $, el, fill } from "./dom.js";
import { bounds, meta } from "./meta.js";

function select(name, options, value, label) {
  return el("select", { "data-field": name, "aria-label": label },
    options.map(([v, text]) => el("option", { value: v, selected: v === value }, text)));
}

const kindOf = (name) => meta.modifier_kinds.find((k) => k.name === name);

/** "strength kept (0–1)", "torque cap (N m)": the label and the range or unit. */
function kindLabel(kind) {
  const range = kind.min !== null && kind.max !== null ? `${kind.min}–${kind.max}` : kind.unit;
  return `${kind.label} (${range})`;
}

/** Set a value input's bounds and step to those of the modifier kind. */
function setBounds(input, kind) {
  for (const name of ["min", "max"]) input.removeAttribute(name);
  for (const [name, v] of Object.entries(bounds(kind))) input.setAttribute(name, String(v));
}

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
      const kind = kindOf("strength");
      this.set([...this.get(), { joint: meta.joints[0], action: meta.actions[0], side: meta.default_side,
        kind: kind.name, value: kind.max }]);
      this.list.lastElementChild?.querySelector("select")?.focus();
      this.onChange();
    });
  }

  /** A value that leaves the muscle as it is: all strength kept, or a cap at its normal-gait peak. */
  neutral(kind, joint, action, side) {
    if (kind === "strength") return String(kindOf(kind).max);
    const cap = this.capFor(joint, action, side);
    return cap === null ? "" : String(cap);
  }

  row(m, index) {
    const n = index + 1;
    const value = el("input", { type: "number", "data-field": "value", value: String(m.value),
      "aria-label": `Modifier ${n} value`, required: true });
    setBounds(value, kindOf(m.kind));
    const remove = el("button", { type: "button", class: "small", "aria-label": `Remove modifier ${n}`,
      onclick: () => {
        this.set(this.get().filter((_, i) => i !== index));
        // keep the focus here: the row now in this place, else the one before, else the Add button
        const rows = this.list.querySelectorAll(".custom-row button");
        (rows[index] || rows[index - 1] || $("custom-add")).focus();
        this.onChange();
      } }, "✕");
    const pairs = (list) => list.map((v) => [v, v]);
    const row = el("div", { class: "custom-row", role: "group", "aria-label": `Modifier ${n}` },
      select("joint", pairs(meta.joints), m.joint, `Modifier ${n} joint`),
      select("action", pairs(meta.actions), m.action, `Modifier ${n} muscle action`),
      select("side", meta.sides.map((s) => [s.value, s.value]), m.side, `Modifier ${n} side`),
      select("kind", meta.modifier_kinds.map((k) => [k.name, kindLabel(k)]), m.kind, `Modifier ${n} kind`),
      value, remove);
    row.addEventListener("change", (event) => {
      if (event.target.dataset.field === "kind") {
        setBounds(value, kindOf(event.target.value));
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
    fill(this.list, modifiers.slice(0, meta.max_custom).map((m, i) => this.row(m, i)));
    $("custom-add").disabled = modifiers.length >= meta.max_custom;
    $("custom-count").textContent = modifiers.length ? ` (${modifiers.length})` : "";
  }
}
