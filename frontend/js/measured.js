// A measured gait: a CSV of one averaged cycle (README, "A measured gait"), checked and scored by the server
// (POST /api/score, the one validation), plotted as its own series. It is kept in this page only (neither
// in the URL nor on disk) and sent to no one but this server.

import { postJSON } from "./api.js";
import { $ } from "./dom.js";
import { OKABE_ITO } from "./palette.js";
import { lineTrace } from "./plot-base.js";
import { MODEL_MASS_KG } from "./reference.js";

export const MEASURED_STYLE = { color: OKABE_ITO.black, width: 2.5, dash: "dot" };
/** Plot key (cycle-plots.js) → CSV column; moments are N·m/kg, drawn × the model's mass like the human band. */
const COLUMN = {
  hip_flexion_deg: "hip_flexion_deg", knee_flexion_deg: "knee_flexion_deg",
  ankle_dorsiflexion_deg: "ankle_dorsiflexion_deg", hip_moment_nm: "hip_moment_nm_kg",
  knee_moment_nm: "knee_moment_nm_kg", ankle_moment_nm: "ankle_moment_nm_kg",
};
export const ANGLE_COLUMNS = ["percent", "hip_flexion_deg", "knee_flexion_deg", "ankle_dorsiflexion_deg"];

/**
 * Columns of a CSV text: header → values, a number per cell or null where a cell is empty or not a number
 * (the server then names its row). Separators: comma or semicolon; quotes around a cell are dropped.
 */
export function parseCSV(text) {
  const lines = text.replace(/^\uFEFF/, "").split(/\r?\n/).filter((line) => line.trim() !== "");
  if (!lines.length) throw new Error("the file is empty");
  const separator = lines[0].includes(";") && !lines[0].includes(",") ? ";" : ",";
  const header = lines[0].split(separator).map((h) => h.trim().replace(/^"(.*)"$/, "$1"));
  const columns = Object.fromEntries(header.map((h) => [h, []]));
  lines.slice(1).forEach((line) => {
    const cells = line.split(separator);
    header.forEach((h, i) => {
      const cell = (cells[i] ?? "").trim().replace(/^"(.*)"$/, "$1");
      const value = Number(cell);
      columns[h].push(cell === "" || !Number.isFinite(value) ? null : value);
    });
  });
  return columns;
}

export class MeasuredGait {
  /** @param {{getState: () => object, onChange: () => void}} options  onChange: added, removed or re-scored */
  constructor({ getState, onChange }) {
    Object.assign(this, { getState, onChange });
    this.gait = null; // {name, curves, score, scoredFor}
    $("measured-file").addEventListener("change", (event) => {
      const file = event.target.files[0];
      if (file) this.load(file);
      event.target.value = "";
    });
    $("measured-remove").addEventListener("click", () => this.remove());
  }

  say(text, isError = false) {
    $("measured-note").textContent = text;
    $("measured-note").classList.toggle("form-error", isError);
  }

  async load(file) {
    this.say(`Reading ${file.name}…`);
    let curves;
    try {
      curves = parseCSV(await file.text());
    } catch (error) {
      this.say(`${file.name}: ${error.message}`, true);
      return;
    }
    try {
      const score = await this.score(curves);
      this.gait = { name: file.name, curves, score, scoredFor: this.scoreKey() };
      this.say(`${file.name}: ${curves.percent.length} rows, scored against the reference.`);
    } catch (error) {
      this.say(`${file.name} was not added: ${error.message}`, true);
    }
    this.update();
  }

  remove() {
    this.gait = null;
    this.say("");
    this.update();
  }

  update() {
    $("measured-remove").hidden = !this.gait;
    $("fit-run").disabled = !this.gait;
    this.onChange();
  }

  scoreKey() {
    const { reference, hip } = this.getState();
    return `${reference}|${hip}`;
  }

  score(curves) {
    const { reference, hip } = this.getState();
    return postJSON("/api/score", { curves, reference, hip });
  }

  /** Score again if the reference or hip option changed since (then onChange). */
  async refresh() {
    if (!this.gait || this.gait.scoredFor === this.scoreKey()) return;
    const gait = this.gait;
    gait.scoredFor = this.scoreKey();
    try {
      gait.score = await this.score(gait.curves);
    } catch (error) {
      gait.score = null;
      this.say(`${gait.name} could not be scored: ${error.message}`, true);
    }
    if (this.gait === gait) this.onChange();
  }

  /** The measured angles (the POST /api/fit body's curves), or null. */
  angles() {
    return this.gait ? Object.fromEntries(ANGLE_COLUMNS.map((c) => [c, this.gait.curves[c]])) : null;
  }

  /** The measured curve on a cycle plot (decorator of cycle-plots.js); moments only when the file has them. */
  decorate(spec, data) {
    const values = this.gait?.curves[COLUMN[spec.key]];
    if (!values) return;
    const y = spec.quantity === "moment" ? values.map((v) => v * MODEL_MASS_KG) : values;
    data.push(lineTrace(this.gait.curves.percent, y, `Measured: ${this.gait.name}`, MEASURED_STYLE, "measured"));
  }

  legend() {
    if (!this.gait) return [];
    const moments = this.gait.curves.hip_moment_nm_kg ? `, moments × ${MODEL_MASS_KG} kg` : ", no moments";
    return [{ kind: "measured", text: `Measured: ${this.gait.name}${moments}`, style: MEASURED_STYLE }];
  }
}
