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
  if (result.pathology_note) {
    return { tone: "fail", headline: "Not simulated — this pathology is not defined at these gait parameters",
      detail: result.pathology_note };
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

/** Show a result's status in `node`, with `contact` (a sentence on the ground contact) beside it. */
export function renderStatus(node, result, contact = null) {
  const { tone, headline, detail } = describeStatus(result);
  node.className = `status-banner tone-${tone}`;
  node.dataset.status = result.status;
  const note = result.cycle_note ? el("p", { class: "cycle-note" }, `Gait cycle: ${result.cycle_note}.`) : null;
  const ground = contact ? el("p", { class: "contact-note", id: "contact-note" }, contact) : null;
  fill(node, el("p", { class: "headline", id: "status-headline" }, headline), ground, el("p", {}, detail), note);
}

/**
 * Show an API or network error in `node` in words. `label` names the page's input the error points at
 * (null if it points at none): the server's field path is replaced by it, or dropped.
 */
export function renderError(node, error, label = null) {
  node.className = "status-banner tone-error";
  node.dataset.status = "error";
  const what = error.status === 422 ? "These inputs cannot be simulated" : "Could not simulate";
  const text = error.message || String(error);
  const reason = error.field && text.startsWith(`${error.field}: `) ? text.slice(error.field.length + 2) : text;
  const detail = label ? `${label}: ${reason}` : reason[0].toUpperCase() + reason.slice(1);
  const logged = error.id ? el("p", { id: "status-error-id" },
    `This is a fault of the server, not of the inputs: it logged it as ${error.id} (quote it in a report).`) : null;
  fill(node, el("p", { class: "headline", id: "status-headline" }, what), el("p", { id: "status-detail" }, detail),
    logged);
}
