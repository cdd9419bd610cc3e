// Closest simulated pathology to the measured gait: POST /api/fit, shown as a small ranked table with
// "Open" per row (opens that preset at that severity as the live scenario).

import { postJSON } from "./api.js";
import { $, el, fill, fmt, table } from "./dom.js";
import { fromSearch } from "./state.js";

export class FitView {
  /** @param {{measured: import("./measured.js").MeasuredGait, getState: () => object,
   *   onOpen: (state: object) => void}} options */
  constructor({ measured, getState, onOpen }) {
    Object.assign(this, { measured, getState, onOpen });
    this.answer = null;
    $("fit-run").addEventListener("click", () => this.run());
  }

  async run() {
    const curves = this.measured.angles();
    if (!curves) return;
    const side = this.getState().side;
    $("fit-run").disabled = true;
    $("fit").dataset.state = "running";
    fill($("fit-table"), el("p", { class: "hint" }, "Searching each preset's severities (a minute at most)…"));
    try {
      this.answer = await postJSON("/api/fit", { curves, side });
      this.render(this.answer);
      $("fit").dataset.state = "done";
    } catch (error) {
      fill($("fit-table"), el("p", { class: "form-error", role: "alert" }, `The fit failed: ${error.message}`));
      $("fit").dataset.state = "error";
    } finally {
      $("fit-run").disabled = !this.measured.gait;
    }
  }

  render(answer) {
    const open = (row) => {
      // the severity slider holds whole percents: within the search's 1 % tolerance
      const severity = Math.round(row.severity_pct ?? 0);
      // the fit simulates the default gait parameters and step limit: open the gait that was fitted
      const { gait, maxSteps } = fromSearch("");
      const state = { ...this.getState(), preset: row.preset, severity, side: answer.side, custom: [], gait, maxSteps };
      return el("button", { type: "button", class: "small", onclick: () => this.onOpen(state),
        disabled: row.distance_deg === null, "aria-label": `Open ${row.title} at ${severity} %` }, "Open");
    };
    const rows = answer.ranking.map((row) => [String(row.rank), row.title,
      row.preset === "normal" ? "–" : fmt(row.severity_pct, 1), fmt(row.distance_deg, 2),
      row.walking_between_pct ? `${fmt(row.walking_between_pct[0], 0)}–${fmt(row.walking_between_pct[1], 0)}` : "none",
      open(row)]);
    fill($("fit-table"),
      table(`Closest simulated pathology (${answer.side} leg)`,
        ["Rank", "Preset", "Severity (%)", "Distance: sagittal GPS (°)", "Walks at (%)", ""], rows, 2),
      el("p", { id: "fit-note", class: answer.ties.length ? "fit-ties" : "hint" }, `${answer.note}.`),
      el("p", { class: "hint" }, `Tie threshold ${fmt(answer.tie_deg, 2)}°: the spread (SD) of healthy adults' `
        + "sagittal GPS. Only severities that walk are candidates."
        + (answer.complete ? "" : " The time limit stopped the search early.")));
  }
}
