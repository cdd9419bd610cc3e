// The model assumptions of a request (contact model and controller gains, issue 13): their URL form and
// their part of the API body. Only values the user changed are held; ranges and defaults are the server's
// (read from its schema by model-options.js), so nothing here repeats them.

/** [state key, URL key, path in the body's "model"]; lists (α, Λ) are comma-separated in the URL. */
export const MODEL_FIELDS = [
  ["contact", "contact", ["contact"]],
  ["law", "law", ["controller", "law"]],
  ["alpha", "alpha", ["controller", "alpha"]],
  ["lam", "lam", ["controller", "lam"]],
  ["k", "k", ["controller", "k"]],
  ["boundary", "phi", ["controller", "boundary"]],
  ["kd", "kd", ["controller", "kd"]],
];

const TEXT = new Set(["contact", "law"]);
const LISTS = new Set(["alpha", "lam"]);

/** The model values a query string sets (malformed ones are dropped; the server checks the ranges). */
export function parseModel(q) {
  const model = {};
  for (const [key, urlKey] of MODEL_FIELDS) {
    const text = q.get(urlKey);
    if (text === null || text === "") continue;
    if (TEXT.has(key)) model[key] = text;
    else if (LISTS.has(key)) {
      const values = text.split(",").map(Number);
      if (values.every(Number.isFinite)) model[key] = values;
    } else if (Number.isFinite(Number(text))) model[key] = Number(text);
  }
  return model;
}

/** Append the model values to a URLSearchParams. */
export function formatModel(q, model = {}) {
  for (const [key, urlKey] of MODEL_FIELDS) {
    if (model[key] !== undefined) q.set(urlKey, LISTS.has(key) ? model[key].join(",") : String(model[key]));
  }
}

/** {model: {contact, controller: {…}}} with the values set, or {} (the server's defaults). */
export function modelBody(model = {}) {
  const out = {};
  for (const [key, , path] of MODEL_FIELDS) {
    if (model[key] === undefined) continue;
    let node = out;
    for (const part of path.slice(0, -1)) node = node[part] ??= {};
    node[path.at(-1)] = model[key];
  }
  return Object.keys(out).length ? { model: out } : {};
}
