// The model's normal gait under a state's gait parameters, reference and leg (state.js normalBody): its
// analysis and its cycle legs, fetched once per body (a server-cached request) and kept.

import { api } from "./api.js";
import { normalBody } from "./state.js";

const keyOf = (state) => JSON.stringify(normalBody(state));

export class NormalGait {
  constructor() {
    this.cycles = new Map(); // normalBody JSON → cycle legs of the model's normal gait (null: it has no cycle)
    this.analyses = new Map(); // normalBody JSON → the normal gait's analysis (About the model, its cycle)
  }

  /** The analysis of the model's normal gait for the state's inputs. */
  async analysis(state) {
    const key = keyOf(state);
    if (!this.analyses.has(key)) this.analyses.set(key, await api.simulate(normalBody(state)));
    return this.analyses.get(key);
  }

  /** The cycle legs of the model's normal gait for the state's inputs, fetched if not known (null: no cycle). */
  async fetchCycle(state) {
    const key = keyOf(state);
    if (!this.cycles.has(key)) this.cycles.set(key, (await this.analysis(state)).cycle?.legs || null);
    return this.cycles.get(key);
  }

  /** The cycle legs known for the state's inputs (undefined: not fetched yet, null: no cycle). */
  cycle(state) {
    return this.cycles.get(keyOf(state));
  }

  /** Keep the normal gait a result of `state` carries along its cycle. */
  remember(state, result) {
    if (result.cycle?.normal) this.cycles.set(keyOf(state), result.cycle.normal);
  }
}
