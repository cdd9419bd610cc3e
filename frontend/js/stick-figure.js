// Stick-figure animation of the biped over the simulated cycle: play/pause, scrub, the phase named.

import { $ } from "./dom.js";
import { phaseLongName } from "./meta.js";
import { LEG_COLOUR } from "./palette.js";
import { phaseAt } from "./phases.js";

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

  /** New data: the result's stick_figure, the phases to name and the stride time (s); null clears. */
  setData(stick, phases, strideTime) {
    this.data = stick ? { stick, phases, strideTime: strideTime || 1.2 } : null;
    this.playButton.disabled = !stick;
    this.scrub.disabled = !stick;
    if (!stick) {
      this.pause();
      this.svg.replaceChildren();
      this.caption.textContent = "No gait cycle to animate.";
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
    };
    const { ground, trail: t, torso, stance, swing, joints } = this.parts;
    this.svg.replaceChildren(ground, t, swing, torso, stance, ...joints);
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
    const phase = phaseAt(phases, this.percent);
    this.scrub.value = String(Math.round(this.percent));
    this.scrub.setAttribute("aria-valuetext", `${Math.round(this.percent)} % — ${phaseLongName(phase.name)}`);
    this.caption.dataset.phase = phase.name;
    this.caption.textContent = `${Math.round(this.percent)} % of the cycle — ${phase.name} `
      + `(${phaseLongName(phase.name)}); ${stanceSide} leg in stance`;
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
