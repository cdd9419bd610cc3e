// What the API accepts (GET /api/meta): every range, default, limit and vocabulary of a request, and the
// Rancho phases. Loaded once at start-up, before any control is built; the page keeps no copy of them.

/** The server's answer to GET /api/meta (set by setMeta at start-up). */
export let meta = null;

export function setMeta(value) {
  meta = Object.freeze(value);
}

/** The long name of a Rancho phase ("LR" → "loading response"), or the abbreviation if unknown. */
export function phaseLongName(name) {
  return meta?.phases.find((p) => p.name === name)?.long_name || name;
}

/** The values of a list of {value, label} choices. */
export const values = (choices) => choices.map((c) => c.value);

/** The <input> attributes of a number field's bounds and step (an unbounded side sets nothing). */
export function bounds(field) {
  const out = { step: field.step };
  if (field.min !== null) out.min = field.min;
  if (field.max !== null) out.max = field.max;
  return out;
}
