// Stick-figure animation of the biped over the simulated cycle (or, for a failed walk, over time up to the
// failure): play/pause, scrub, the phase or the time named.

import { $ } from "./dom.js";
import { meta, phaseLongName } from "./meta.js";
import { LEG_COLOUR } from "./palette.js";
import { phaseAt } from "./phases.js";

/** Rancho phases of a leg in stance (the rest are swing). */

const SVG = "http://www.w3.org/2000/svg";

function svgEl(tag, attrs) {
  const node = document.createElementNS(SVG, tag);
  for (const [k, v] of Object.entries(attrs)) node.setAttribute(k, v);
  return node;
}

export class StickFigure {
  constructor() {
    this.svg = $("stick-svg");
    this.scrub = $("stick-scrub");
    this.playButton = $("stick-play");
    this.caption = $("stick-caption");
    this.speed = $("stick-speed");
    this.data = null;
    this.percent = 0;
    this.playing = false;
    this.frame = null;
    this.playButton.addEventListener("click", () => (this.playing ? this.pause() : this.play()));
    this.scrub.addEventListener("input", () => { this.pause(); this.seek(Number(this.scrub.value)); });
  }

  /**
   * New data: the result's stick_figure over the cycle, the phases to name, the stride time (s) and the
   * cycle's leg ({side, toeOffPct, timing}) so the caption can say when human phase timing and the model's
   * own stance disagree; null clears.
   */
  setData(stick, phases, strideTime, leg = {}) {
    this.data = stick ? { stick, phases, strideTime: strideTime || 1.2, leg } : null;
    this.show(stick, "No gait cycle to animate.");
  }

  /** A failed walk's timeline (analysis/timeline.py): the biped over time up to the failure. */
  setTimeline(timeline) {
    const stick = { percent: timeline.time_s, stance_side: timeline.stance_side, points: timeline.points };
    this.data = { stick, timeline, strideTime: timeline.time_s.at(-1) || 1 };
    this.show(stick, "Nothing simulated to animate.");
  }

  show(stick, emptyText) {
    this.playButton.disabled = !stick;
    this.scrub.disabled = !stick;
    if (!stick) {
      this.pause();
      this.svg.replaceChildren();
      this.caption.textContent = emptyText;
      return;
    }
    this.buildScene(stick);
    this.seek(this.percent);
  }

  buildScene(stick) {
    const xs = Object.values(stick.points).flatMap((p) => p.x);
    const ys = Object.values(stick.points).flatMap((p) => p.y);
    const x0 = Math.min(...xs) - 0.15;
    const width = Math.max(...xs) + 0.15 - x0;
    const top = Math.max(...ys) + 0.1;
    this.svg.setAttribute("viewBox", `${x0} ${-top} ${width} ${top + 0.12}`);
    const hip = stick.points.hip;
    const trail = hip.x.map((x, i) => `${x},${-hip.y[i]}`).join(" ");
    this.parts = {
      ground: svgEl("line", { x1: x0, x2: x0 + width, y1: 0, y2: 0, class: "ground" }),
      trail: svgEl("polyline", { points: trail, class: "trail" }),
      torso: svgEl("polyline", { class: "torso" }),
      stance: svgEl("polyline", { class: "leg" }),
      swing: svgEl("polyline", { class: "leg" }),
      joints: ["stance_knee", "hip", "swing_knee"].map(() => svgEl("circle", { r: 0.025, class: "joint" })),
      failure: svgEl("circle", { r: 0.06, class: "failure-mark" }),
    };
    const { ground, trail: t, torso, stance, swing, joints, failure } = this.parts;
    this.svg.replaceChildren(ground, t, swing, torso, stance, ...joints, failure);
  }

  seek(percent) {
    this.percent = Math.max(0, Math.min(100, percent));
    if (!this.data) return;
    const { stick, phases } = this.data;
    const i = Math.round(this.percent * (stick.percent.length - 1) / 100);
    const p = (name) => [stick.points[name].x[i], -stick.points[name].y[i]];
    const line = (...names) => names.map((n) => p(n).join(",")).join(" ");
    const stanceSide = stick.stance_side[i];
    const swingSide = stanceSide === "right" ? "left" : "right";
    const { torso, stance, swing, joints } = this.parts;
    torso.setAttribute("points", line("hip", "torso_top"));
    stance.setAttribute("points", line("stance_foot", "stance_knee", "hip"));
    stance.setAttribute("stroke", LEG_COLOUR[stanceSide]);
    swing.setAttribute("points", line("hip", "swing_knee", "swing_tip"));
    swing.setAttribute("stroke", LEG_COLOUR[swingSide]);
    ["stance_knee", "hip", "swing_knee"].forEach((name, k) => {
      const [cx, cy] = p(name);
      joints[k].setAttribute("cx", cx);
      joints[k].setAttribute("cy", cy);
    });
    this.scrub.value = String(Math.round(this.percent));
    const last = i === stick.percent.length - 1;
    this.parts.failure.setAttribute("visibility", this.data.timeline && last ? "visible" : "hidden");
    if (this.data.timeline) {
      const [cx, cy] = p("hip");
      this.parts.failure.setAttribute("cx", cx);
      this.parts.failure.setAttribute("cy", cy);
      this.describeTime(i, stanceSide, last);
    } else {
      this.describePhase(phases, stanceSide);
    }
  }

  /** The caption of a cycle frame: the phase at the chosen timing, and the model's own stance or swing. */
  describePhase(phases, stanceSide) {
    const { side, toeOffPct, timing } = this.data.leg;
    const phase = phaseAt(phases, this.percent);
    const pct = Math.round(this.percent);
    let mismatch = "";
    if (side && timing === "standard") {
      // the standard stance phases end at or before the human toe-off
      const phaseSaysStance = phase.end_pct <= meta.human_toe_off_pct;
      const legInStance = stanceSide === side;
      if (phaseSaysStance !== legInStance) {
        mismatch = ` at human timing, but the model's ${side} leg is in ${legInStance ? "stance" : "swing"} `
          + `(its toe-off: ${Math.round(toeOffPct)} %)`;
      }
    }
    this.scrub.setAttribute("aria-valuetext", `${pct} % — ${phaseLongName(phase.name)}`);
    this.caption.dataset.phase = phase.name;
    this.caption.textContent = `${pct} % of the cycle — ${phase.name} (${phaseLongName(phase.name)})${mismatch}; `
      + `${stanceSide} leg in stance`;
  }

  /** The caption of a failed walk's frame: time, step, the leg in stance, and the failure at the end. */
  describeTime(i, stanceSide, last) {
    const { timeline } = this.data;
    const t = timeline.time_s[i];
    const end = timeline.failure_time_s;
    this.caption.dataset.phase = "";
    const text = `t = ${t.toFixed(2)} s, step ${timeline.step[i] + 1}, ${stanceSide} leg in stance`
      + (last ? ` — the moment of failure (t = ${end.toFixed(2)} s)` : ` (fails at t = ${end.toFixed(2)} s)`);
    this.scrub.setAttribute("aria-valuetext", text);
    this.caption.textContent = text;
  }

  play() {
    if (!this.data || this.playing) return;
    this.playing = true;
    this.playButton.textContent = "Pause";
    this.playButton.setAttribute("aria-pressed", "true");
    let last = performance.now();
    const tick = (now) => {
      const speed = Number(this.speed.value) || 1;
      const advance = ((now - last) / 1000) * speed / this.data.strideTime * 100;
      last = now;
      if (this.data.timeline && this.percent + advance >= 100) { // a failure plays once, to its end
        this.seek(100);
        this.pause();
        return;
      }
      this.seek((this.percent + advance) % 100);
      this.frame = requestAnimationFrame(tick);
    };
    this.frame = requestAnimationFrame(tick);
  }

  pause() {
    this.playing = false;
    cancelAnimationFrame(this.frame);
    this.playButton.textContent = "Play";
    this.playButton.setAttribute("aria-pressed", "false");
  }
}
