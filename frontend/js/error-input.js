// The page's input an API error points at (its `field`, a path into the request body), and that input's name.

import { $ } from "./dom.js";

/** The page's input an API error names (gait.speed → #gait-speed, pathology.custom.0.strength → the first
 * modifier's value), or null when the field is none of the page's inputs. */
export function inputOfField(field) {
  const parts = field.split(".");
  if (parts[0] === "gait") return $(`gait-${parts[1]}`);
  if (parts[0] === "pathology" && parts[1] === "custom" && parts.length > 2) {
    return document.querySelectorAll(".custom-row [data-field=value]")[Number(parts[2])] || null;
  }
  if (parts[0] === "pathology") return $(parts[1] || "") || null;
  if (parts[0] === "model") {
    const last = parts.at(-1);
    return /^\d+$/.test(last) ? $(`model-${parts.at(-2)}-${last}`) : $(`model-${last}`);
  }
  return { max_steps: $("max-steps"), reference: $("reference"), hip: $("hip") }[field] || null;
}

/** The name the page shows for `input`: its label, its aria-label or its id. */
export function inputName(input) {
  return (input.labels?.[0]?.textContent || input.getAttribute("aria-label") || input.id).trim();
}
