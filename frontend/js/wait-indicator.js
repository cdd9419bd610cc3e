// The busy indicator of a simulation request: what is waited for and for how long, the spinner and dimmed plots
// once a wait is slow, and the body's data-busy (the browser tests wait on it).

import { $ } from "./dom.js";

/** A wait shorter than this (ms) neither spins the spinner nor dims the plots: no flicker on a fast answer,
 * and no animation competing with the drawing for the CPU (about a third of a redraw's browser CPU time in
 * headless Chromium, benchmarks/bench_page.py; docs/speed.md). */
const SLOW_WAIT_MS = 300;

/** The spinner turning and the plots dimmed: from SLOW_WAIT_MS into a wait. */
function showSlowWait(on) {
  $("busy").classList.toggle("slow", on);
  $("plots").classList.toggle("stale", on);
}

export class WaitIndicator {
  /**
   * @param {object} texts
   * @param {() => string} texts.waiting  what is waited for (read again each tick)
   * @param {() => string} texts.idle  the text once the wait ends
   */
  constructor({ waiting, idle }) {
    Object.assign(this, { waiting, idle });
    this.since = 0;
    this.ticker = null; // counts the seconds of a wait
    this.slowTimer = null; // set from the start of a wait to its end
  }

  /** A wait starts (true) or ends (false). */
  set(busy) {
    document.body.dataset.busy = String(busy);
    $("busy").classList.toggle("active", busy);
    clearInterval(this.ticker);
    if (!busy) {
      clearTimeout(this.slowTimer);
      this.slowTimer = null;
      showSlowWait(false);
      $("busy-text").textContent = this.idle();
      return;
    }
    this.slowTimer ??= setTimeout(() => showSlowWait(true), SLOW_WAIT_MS);
    this.since = performance.now();
    const tick = () => {
      $("busy-text").textContent = `${this.waiting()} ${((performance.now() - this.since) / 1000).toFixed(0)} s`;
    };
    tick();
    this.ticker = setInterval(tick, 500);
  }

  /** The answer is here: the drawing follows at once, without a slow-wait animation. */
  answered() {
    clearTimeout(this.slowTimer);
  }
}
