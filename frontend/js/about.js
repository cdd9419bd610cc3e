// "About the model": why the model's normal gait differs from humans, with the numbers of its normal gait
// under the page's gait parameters and reference (taken from that result, never written here).

import { el, fill, fmt } from "./dom.js";

const FACTS = [
  "Point feet: no foot segment, so no heel strike, heel rise or roll-over; the ankle angle is the shank's "
  + "angle against a virtual foot kept flat in stance and level in swing.",
  "Single support only: the impact of the landing foot swaps the legs instantly, so toe-off is the opposite "
  + "contact and falls at the stance share of a symmetric cycle (50 %), not at humans' 62 %.",
  "The paper's constraints prescribe the gait's shape (erect torso, constant torso speed, a parabolic "
  + "swing-tip path, a stance-knee bias, x_T = 2 x3); the sliding-mode controller computes the torques that "
  + "follow them, and weakness modifies those torques (Ephanov & Hurmuzlu 2001, §2–3).",
  "The stance foot's ground reaction follows from the centre-of-mass acceleration; the paper pins the foot "
  + "whatever its sign, and a unilateral contact would end the walk where the ground had to pull.",
];

function row(joint, comparison) {
  const j = comparison.reference.joints[joint];
  return el("li", {}, `${joint}: shape correlation r = ${fmt(j.correlation, 2)}, GVS ${fmt(j.gvs)}° `
    + `against the human mean`);
}

/** Fill `node` from `normal`, the analysis of the model's normal gait (null: not available). */
export function renderAbout(node, normal) {
  const facts = el("ul", {}, FACTS.map((f) => el("li", {}, f)));
  if (!normal?.comparison || !normal.phases) {
    fill(node, facts, el("p", { class: "hint" }, "The numbers appear once the model's normal gait has been "
      + "simulated for these inputs."));
    return;
  }
  const c = normal.comparison;
  const p = c.percentile;
  const ref = c.reference.reference.title;
  const numbers = el("ul", { id: "about-numbers" },
    el("li", { id: "about-toe-off" }, `Toe-off at ${fmt(normal.phases.model_toe_off_pct, 0)} % of the cycle `
      + `(humans: ${fmt(normal.phases.human_toe_off_pct, 0)} %).`),
    row("hip", c), row("knee", c), row("ankle", c),
    el("li", { id: "about-gps" }, `Sagittal GPS ${fmt(c.reference.sagittal_gps)}°`
      + (p ? ` — percentile ${fmt(p.percentile, 0)} among ${p.n_normal} normal adults.` : ".")));
  const hip = c.reference.joints.hip.correlation;
  const ankle = c.reference.joints.ankle.correlation;
  fill(node, facts,
    el("h3", {}, `The model's normal gait against ${ref}`), numbers,
    el("p", {}, `What agrees: the hip's flexion–extension pattern (r = ${fmt(hip, 2)}). What cannot: the `
      + `ankle (r = ${fmt(ankle, 2)}) — without a foot there is no plantarflexion push-off or heel rise. `
      + "So a pathological gait is best read against the model's own normal gait (GVS vs model normal, "
      + "effort change), and against humans only with this in mind."));
}
