// The status banner: does the model walk, or does it fall at step k, and why; API errors in words.

import { el, fill, fmt } from "./dom.js";

// The simulator's failure causes in plain words (the full message is shown underneath).
const CAUSES = {
  "fall-hip": "the hip dropped too low",
  "fall-torso": "the torso tipped over",
  "strike-behind": "the swing foot struck the ground behind the stance foot",
  scuff: "the swing foot scuffed the ground early",
  flight: "the stance foot would leave the ground",
  impulse: "the foot-strike impulse pulled the foot up",
  "no-lift-off": "the trailing foot did not lift off",
  "never-ends": "the step never ended",
  singular: "the swing knee locked straight (no posture fits the gait)",
  diverged: "the joint motion diverged",
  integration: "the integration failed",
};

/** {tone, headline, detail} of a simulation result. */
export function describeStatus(result) {
  const status = result.status || "unknown";
  const f = result.failure;
  if (status.startsWith("walking")) {
    const steps = result.steps?.length ?? 0;
    const periodic = result.converged ? `steady period-${result.period_steps} gait` : "not yet periodic";
    return { tone: "ok", headline: `Walks — ${periodic}, ${steps} steps simulated`, detail: result.message };
  }
  if (status === "timeout") {
    return { tone: "fail", headline: "Timed out — the server stopped the simulation at its time limit",
      detail: `${result.message}. Fewer steps (Advanced) make it quicker.` };
  }
  if (f) {
    const verb = status === "fell" ? "Falls" : "Fails";
    const cause = CAUSES[f.cause] || f.cause;
    return {
      tone: "fail",
      headline: `${verb} at step ${f.step} (t = ${fmt(f.time_s, 2)} s) — ${cause}`,
      detail: f.message || result.message,
    };
  }
  return { tone: "fail", headline: status, detail: result.message };
}

/** Show a result's status in `node`. */
export function renderStatus(node, result) {
  const { tone, headline, detail } = describeStatus(result);
  node.className = `status-banner tone-${tone}`;
  node.dataset.status = result.status;
  const note = result.cycle_note ? el("p", { class: "cycle-note" }, `Gait cycle: ${result.cycle_note}.`) : null;
  fill(node, el("p", { class: "headline", id: "status-headline" }, headline), el("p", {}, detail), note);
}

/** Show an API or network error in `node`. */
export function renderError(node, error) {
  node.className = "status-banner tone-error";
  node.dataset.status = "error";
  const what = error.status === 422 ? "The server rejected an input" : "Could not simulate";
  fill(node, el("p", { class: "headline", id: "status-headline" }, what), el("p", {}, error.message || String(error)));
}
