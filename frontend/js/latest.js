// Run the latest request only: debounce bursts of input, abort the request in flight when a newer one
// starts, and drop any answer that is not the newest, so the page never shows a stale result.

export class LatestRunner {
  /**
   * @param {object} hooks
   * @param {(input, signal: AbortSignal) => Promise} hooks.run  the request
   * @param {(output, input, info) => void} hooks.onResult  called with the newest answer only
   * @param {(error, input) => void} hooks.onError  API errors (aborts are silent)
   * @param {(busy: boolean) => void} hooks.onBusy
   * @param {number} [hooks.delay]  debounce in ms
   */
  constructor({ run, onResult, onError, onBusy, delay = 350 }) {
    Object.assign(this, { run, onResult, onError, onBusy, delay });
    this.timer = null;
    this.controller = null;
    this.generation = 0;
  }

  /** Ask for `input`; `immediate` skips the debounce (a slider release, a select change). */
  schedule(input, { immediate = false } = {}) {
    const requestedAt = performance.now();
    clearTimeout(this.timer);
    this.timer = setTimeout(() => this.start(input, requestedAt), immediate ? 0 : this.delay);
    this.onBusy(true);
  }

  async start(input, requestedAt) {
    this.timer = null;
    this.controller?.abort();
    const controller = new AbortController();
    this.controller = controller;
    const generation = ++this.generation;
    try {
      const output = await this.run(input, controller.signal);
      if (generation !== this.generation) return;
      await this.onResult(output, input, { requestedAt });
    } catch (error) {
      if (generation !== this.generation || error?.name === "AbortError") return;
      this.onError(error, input);
    } finally {
      if (generation === this.generation && this.timer === null) {
        this.controller = null;
        this.onBusy(false);
      }
    }
  }

  /** Abandon the pending and the in-flight request. */
  cancel() {
    clearTimeout(this.timer);
    this.timer = null;
    this.generation += 1;
    this.controller?.abort();
    this.controller = null;
    this.onBusy(false);
  }

  get busy() {
    return this.timer !== null || this.controller !== null;
  }
}
