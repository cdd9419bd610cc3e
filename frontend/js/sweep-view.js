// The severity-sweep section: its inputs, run/cancel buttons, progress and result text.

import { $, fmt } from "./dom.js";
import { meta } from "./meta.js";
import { pointBody, runPoints, severityList, threshold } from "./sweep-run.js";
import { renderSweepPlots } from "./sweep-plots.js";
import { renderSweepTable } from "./sweep-table.js";

/** What a sweep depends on: the simulation request without severity and custom modifiers. */
const sweepKey = (state) => JSON.stringify(pointBody(state, 0));

export class SweepView {
  /**
   * @param {() => object} getState  the page state
   * @param {(state: object) => void} onOpen  show this state (one point of the sweep) in the main view
   * @param {() => void} onInputs  a sweep input changed (the URL follows)
   */
  constructor({ getState, onOpen, onInputs }) {
    Object.assign(this, { getState, onOpen, onInputs });
    this.points = [];
    this.threshold = null;
    this.controller = null;
    this.state = null; // the page state the points were simulated for
    this.concurrency = 2;
    this.ran = false;
    $("sweep-run").addEventListener("click", () => this.run());
    $("sweep-cancel").addEventListener("click", () => this.cancel());
    for (const id of ["sweep-from", "sweep-to", "sweep-step"]) $(id).addEventListener("change", () => onInputs());
  }

  /** The sweep inputs as part of the page state (`run`: a sweep was started, so a link reruns it). */
  inputs() {
    return { from: Number($("sweep-from").value), to: Number($("sweep-to").value),
      step: Number($("sweep-step").value), run: this.ran };
  }

  setInputs({ from, to, step }, maxSeverity) {
    $("sweep-from").value = String(from);
    $("sweep-to").value = String(to);
    $("sweep-step").value = String(step);
    this.setMax(maxSeverity);
  }

  /** The API's smallest and the preset's largest severity bound the inputs. */
  setMax(maxSeverity) {
    this.maxSeverity = maxSeverity;
    for (const id of ["sweep-from", "sweep-to"]) {
      $(id).min = String(meta.severity.min);
      $(id).max = String(Math.floor(maxSeverity));
    }
  }

  severities() {
    const { from, to, step } = this.inputs();
    return severityList(from, Math.min(to, this.maxSeverity ?? to), step);
  }

  setBusy(busy, text) {
    const section = $("sweep");
    section.dataset.state = busy ? "running" : this.points.length ? "done" : "idle";
    $("sweep-run").disabled = busy;
    $("sweep-cancel").hidden = !busy;
    $("sweep-progress-text").textContent = text;
  }

  progress(done, total) {
    const bar = $("sweep-progress");
    bar.max = total;
    if (done === null) bar.removeAttribute("value");
    else bar.value = done;
  }

  /** The page state of one point: the sweep's own inputs at that severity, without custom modifiers. */
  pointState(severity) {
    return { ...this.state, severity, custom: [] };
  }

  /** Clear the sweep if `state` asks for other simulations than its points (preset, side, gait, …). */
  follow(state) {
    if (this.state && sweepKey(this.state) !== sweepKey(state)) {
      this.clear("The sweep was cleared: its inputs changed (preset, side, reference, gait or model). Run it again.");
    }
  }

  clear(text) {
    this.controller?.abort();
    this.controller = null;
    this.points = [];
    this.threshold = null;
    this.state = null;
    this.ran = false;
    this.progress(0, 1);
    this.setBusy(false, text);
    this.draw();
    this.onInputs();
  }

  /** Redraw the plots, the table and the threshold sentence; resolves when the plots are drawn. */
  draw() {
    const max = this.maxSeverity ?? meta.paper_severity_pct;
    const nodes = { gps: $("plot-sweep-gps"), gvs: $("plot-sweep-gvs"), effort: $("plot-sweep-effort"),
      change: $("plot-sweep-change") };
    const drawn = renderSweepPlots(nodes, this.points, this.threshold, max);
    renderSweepTable($("sweep-table"), this.points, (p) => this.onOpen(this.pointState(p.severity_pct)));
    const t = this.threshold;
    let text = "";
    if (t) {
      const up = t.walkable_up_to_pct === null ? "does not walk even at the lowest severity"
        : `walks up to ${fmt(t.walkable_up_to_pct, 0)} %`;
      const fails = t.fails_at_pct === null ? "walks at every severity tried" : `first fails at ${fmt(t.fails_at_pct, 0)} %`;
      const how = `bisected on the server to ${fmt(t.tolerance_pct, 0)} %, ${t.probes.length} more simulations`;
      text = `Walkable threshold: ${up}; ${fails} (${how})${t.monotone ? "" : "; not monotone: walks again above a failure"}.`;
    }
    $("sweep-threshold").textContent = text;
    return drawn;
  }

  async run() {
    this.cancel();
    const state = this.getState();
    const severities = this.severities();
    this.ran = true;
    this.state = state;
    this.onInputs();
    this.controller = new AbortController();
    this.points = [];
    this.threshold = null;
    this.progress(0, severities.length);
    this.setBusy(true, `Simulating ${severities.length} severities…`);
    this.draw();
    const started = performance.now();
    try {
      await runPoints(state, severities, {
        concurrency: this.concurrency, signal: this.controller.signal,
        onPoint: (point, done, total) => {
          this.points.push(point);
          this.progress(done, total);
          this.setBusy(true, `${done} of ${total} severities simulated…`);
          this.draw();
        },
      });
      this.setBusy(true, `${severities.length} severities simulated; bisecting the threshold on the server…`);
      const out = await threshold(state, severities, this.controller.signal);
      this.points = out.points;
      this.threshold = out.threshold;
      this.draw();
      const seconds = ((performance.now() - started) / 1000).toFixed(1);
      this.setBusy(false, `${severities.length} severities simulated and the threshold bisected in ${seconds} s.`);
    } catch (error) {
      if (error.name !== "AbortError") this.setBusy(false, `Sweep stopped: ${error.message}`);
    } finally {
      this.controller = null;
    }
  }

  cancel() {
    if (!this.controller) return;
    this.controller.abort();
    this.controller = null;
    this.setBusy(false, "Sweep cancelled.");
  }

  /** A click on a sweep point opens that severity in the main view (call once the plots exist). */
  bindClicks() {
    for (const id of ["plot-sweep-gps", "plot-sweep-gvs", "plot-sweep-effort", "plot-sweep-change"]) {
      $(id).on?.("plotly_click", (event) => {
        const x = event.points?.[0]?.x;
        if (this.state && Number.isFinite(x)) this.onOpen(this.pointState(x));
      });
    }
  }
}
