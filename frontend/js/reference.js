// Human reference curves on their own (GET /api/references/{id}), so the grey band shows while the first
// simulation runs and when a result carries none (a timeout). Same shape as a result's reference_curves.

import { getJSON } from "./api.js";

/** The model's total mass (kg, paper Table 1): the API scales human moments (N·m/kg) by it. */
export const MODEL_MASS_KG = 40;

const cache = new Map();

function scaled(curves, factor) {
  return Object.fromEntries(Object.entries(curves || {}).map(([joint, c]) => [joint, {
    ...c, unit: "N.m",
    mean: c.mean.map((v) => (v === null ? null : v * factor)),
    sd: c.sd.map((v) => (v === null ? null : v * factor)),
  }]));
}

/** reference_curves of `id` ({id, title, group, population, n, angle, moment}), cached per id and hip. */
export async function referenceCurves(id, hip, signal) {
  const key = `${id}|${hip}`;
  if (!cache.has(key)) {
    const query = hip === "thigh_inclination" ? "?hip=thigh_inclination" : "";
    const ref = await getJSON(`/api/references/${encodeURIComponent(id)}${query}`, signal);
    cache.set(key, {
      id: ref.id, title: ref.title, group: ref.group, population: ref.population, n: ref.n,
      angle: ref.curves.angle, moment: scaled(ref.curves.moment, MODEL_MASS_KG),
    });
  }
  return cache.get(key);
}
