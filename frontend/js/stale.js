// Views whose inputs no longer match what they draw: dimmed, with a note naming the result they still show.

import { $ } from "./dom.js";

const VIEWS = ["plots", "summary", "stick"];

/** Mark the result views outdated (`reason`: why the current inputs are not what is drawn) or current (null).
 * `shown` names the result on screen (null: nothing simulated yet). */
export function markOutdated(reason, shown) {
  const on = Boolean(reason);
  for (const id of VIEWS) $(id).classList.toggle("outdated", on);
  const note = $("stale-note");
  note.hidden = !on;
  note.textContent = !on ? "" : shown ? `Showing the previous result (${shown}): ${reason}.`
    : `Nothing simulated yet: ${reason}.`;
  document.body.dataset.outdated = String(on);
}
