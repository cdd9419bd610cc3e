// The model assumptions in Advanced: built from the server's schema (GET /openapi.json, SimulateIn.model),
// so every range, default and description is the server's. A server without them shows a note instead.

import { getJSON } from "./api.js";
import { $, el, fill } from "./dom.js";
import { MODEL_FIELDS } from "./model-state.js";

/** Resolve a JSON-schema node: $ref, allOf of one, anyOf/oneOf with null. */
function resolve(schema, node) {
  let n = node;
  for (let i = 0; n && i < 10; i += 1) {
    if (n.$ref) n = { ...n, ...schema.components.schemas[n.$ref.split("/").pop()], $ref: undefined };
    else if (n.allOf?.length === 1) n = { ...n, ...n.allOf[0], allOf: undefined };
    else if (n.anyOf || n.oneOf) {
      const options = (n.anyOf || n.oneOf).filter((o) => o.type !== "null");
      n = { ...n, ...(options.length === 1 ? options[0] : {}), anyOf: undefined, oneOf: undefined,
        enum: n.enum || (options.every((o) => "const" in o) ? options.map((o) => o.const) : undefined) };
    } else return n;
  }
  return n;
}

/** Field descriptors {key, label, description, values | min, max, length, default} from the OpenAPI
 * schema, or null when the server takes no "model" field. */
export async function modelSchema() {
  let schema;
  try {
    schema = await getJSON("/openapi.json");
  } catch {
    return null;
  }
  const body = schema.components?.schemas?.SimulateIn;
  const model = body?.properties?.model && resolve(schema, body.properties.model);
  if (!model?.properties) return null;
  const fields = [];
  for (const [key, , path] of MODEL_FIELDS) {
    let node = model;
    for (const part of path) node = node?.properties?.[part] && resolve(schema, node.properties[part]);
    if (!node) continue;
    const items = node.type === "array" ? resolve(schema, node.items || {}) : node;
    fields.push({
      key, label: node.title || key, description: node.description || "",
      values: items.enum || null,
      min: items.minimum ?? items.exclusiveMinimum, max: items.maximum ?? items.exclusiveMaximum,
      length: node.type === "array" ? node.maxItems ?? node.minItems ?? node.default?.length ?? 1 : 0,
      default: node.default,
    });
  }
  return fields.length ? fields : null;
}

/** The model-assumption inputs; `onChange()` after an edit. */
export class ModelOptions {
  constructor(fields, onChange) {
    this.fields = fields || [];
    const box = $("model-inputs");
    $("model-options").hidden = false;
    if (!fields) {
      fill(box, el("p", { class: "hint", id: "model-absent" }, "This server has no model options: "
        + "it simulates its own contact model and controller."));
      return;
    }
    fill(box, this.fields.map((f) => this.field(f)));
    box.addEventListener("change", () => onChange());
  }

  field(f) {
    const hint = f.description ? el("p", { class: "hint" }, f.description) : null;
    if (f.values) {
      return el("div", { class: "field" }, el("label", { for: `model-${f.key}` }, f.label),
        el("select", { id: `model-${f.key}` },
          f.values.map((v) => el("option", { value: v, selected: v === f.default }, v))),
        hint);
    }
    const input = (id, label, value) => el("input", { id, type: "number", min: f.min, max: f.max, step: "any",
      required: true, value: value ?? "", "aria-label": label });
    if (!f.length) {
      return el("div", { class: "field" }, el("label", { for: `model-${f.key}` }, f.label),
        input(`model-${f.key}`, null, f.default), hint);
    }
    const inputs = Array.from({ length: f.length }, (_, i) =>
      input(`model-${f.key}-${i}`, `${f.label} ${i + 1}`, f.default?.[i]));
    return el("div", { class: "field", role: "group", "aria-labelledby": `model-${f.key}-label` },
      el("span", { class: "group-label", id: `model-${f.key}-label` }, f.label),
      el("div", { class: "number-row", id: `model-${f.key}` }, inputs), hint);
  }

  /** The values that differ from the server's defaults (or all that are set when it has none). */
  read() {
    const model = {};
    for (const f of this.fields) {
      let value;
      if (f.values) value = $(`model-${f.key}`).value;
      else if (!f.length) value = $(`model-${f.key}`).value === "" ? undefined : Number($(`model-${f.key}`).value);
      else value = Array.from({ length: f.length }, (_, i) => Number($(`model-${f.key}-${i}`).value));
      if (value !== undefined && JSON.stringify(value) !== JSON.stringify(f.default)) model[f.key] = value;
    }
    return model;
  }

  write(model = {}) {
    for (const f of this.fields) {
      const value = model[f.key] ?? f.default;
      if (f.length) value?.forEach((v, i) => { const n = $(`model-${f.key}-${i}`); if (n) n.value = String(v); });
      else if (value !== undefined) $(`model-${f.key}`).value = String(value);
    }
  }
}
