#!/usr/bin/env python3
"""The dashboard's drawing cost in headless Chromium, side by side in one run (issue 12).

    python benchmarks/bench_page.py [--repeats 15] [--releases 6]

Starts `pathogait serve` (2 workers, loopback) and Debian's Chromium (/usr/bin/chromium or PATHOGAIT_CHROMIUM)
through Playwright, opens myelodysplasia 50 % and prints:

* the median ms of redrawing a copy of the knee-angle plot with the figure of the other severity (50 and 60 %
  alternately, new objects each time), interleaved so that the ratios hold under load: by Plotly.react (what
  every new result did before), by plot-base.draw (the same, after comparing the figure with the one
  drawn), and draw of an unchanged figure (skipped);
* slider release to every plot drawn, warm (both severities in the server's cache, the page's own cost) and the
  first, cold release, as the page records them in window.pathogait.timings (goals 200 / 250 ms).
"""

from __future__ import annotations

import argparse
import os
import shlex
import signal
import statistics
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).parent))
from bench_api import start_server

CHROMIUM = os.environ.get("PATHOGAIT_CHROMIUM", "/usr/bin/chromium")
FIGURE = "id => JSON.stringify({data: document.getElementById(id).data, layout: document.getElementById(id).layout})"
REDRAW = """async ([figures, repeats]) => {
  const { draw } = await import('/js/plot-base.js');
  const P = window.Plotly, node = document.getElementById('plot-angle-knee');
  const fresh = i => JSON.parse(figures[i % 2]);  // new objects each time, as a new result brings
  const ways = {
    'Plotly.react (before)': gd => (i => { const f = fresh(i); return P.react(gd, f.data, f.layout); }),
    'plot-base.draw': gd => (i => { const f = fresh(i); return draw(gd, f.data, f.layout); }),
    'draw, same figure': gd => (i => { const f = fresh(0); return draw(gd, f.data, f.layout); }),
  };
  const times = {};
  const plots = {};
  for (const name of Object.keys(ways)) {
    const gd = document.createElement('div');
    gd.style.width = `${node.clientWidth}px`;
    gd.style.height = `${node.clientHeight}px`;
    document.body.appendChild(gd);
    const f = fresh(0);
    await P.newPlot(gd, f.data, f.layout);
    plots[name] = ways[name](gd);
    times[name] = [];
  }
  for (let i = 1; i <= repeats; i++) {
    for (const [name, way] of Object.entries(plots)) {
      const t = performance.now();
      await way(i);
      times[name].push(performance.now() - t);
    }
  }
  const median = a => a.sort((x, y) => x - y)[Math.floor(a.length / 2)];
  return Object.fromEntries(Object.entries(times).map(([k, a]) => [k, median(a)]));
}"""
RELEASE = """v => { const s = document.getElementById('severity'); s.value = String(v);
  s.dispatchEvent(new Event('input', {bubbles: true})); s.dispatchEvent(new Event('change', {bubbles: true})); }"""
RENDERED = "n => Number(document.body.dataset.renders) > n && document.body.dataset.busy === 'false'"


def release(page, severity: float) -> dict:
    renders = int(page.get_attribute("body", "data-renders"))
    page.evaluate(RELEASE, severity)
    page.wait_for_function(RENDERED, arg=renders, timeout=300_000)
    return page.evaluate("window.pathogait.timings.at(-1)")


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--repeats", type=int, default=15, help="Plotly.react calls per way")
    parser.add_argument("--releases", type=int, default=6, help="warm slider releases")
    args = parser.parse_args()
    if not 1 <= args.repeats <= 100 or not 1 <= args.releases <= 50:
        parser.error("--repeats must be in 1..100 and --releases in 1..50")
    from playwright.sync_api import sync_playwright

    print("command:", shlex.join(["python", *sys.argv]))
    process, url = start_server(2)
    try:
        with sync_playwright() as playwright:
            browser = playwright.chromium.launch(executable_path=CHROMIUM,
                                                 args=["--headless", "--no-sandbox", "--disable-gpu"])
            page = browser.new_page(viewport={"width": 1440, "height": 900})
            page.goto(url + "/?preset=myelodysplasia&severity=50")
            page.wait_for_function(RENDERED, arg=0, timeout=300_000)
            cold = release(page, 60)
            figures = [page.evaluate(FIGURE, "plot-angle-knee")]
            release(page, 50)
            figures.append(page.evaluate(FIGURE, "plot-angle-knee"))
            warm = [release(page, 60 if i % 2 else 50) for i in range(args.releases)]
            react = page.evaluate(REDRAW, [figures, args.repeats])
            browser.close()
    finally:
        process.send_signal(signal.SIGINT)
        process.wait(timeout=30)
    base = react["Plotly.react (before)"]
    print(f"redrawing the knee-angle plot with the other severity's figure, median of {args.repeats} (interleaved):")
    for name, ms in react.items():
        print(f"  {name:26s} {ms:7.1f} ms  ({ms / base:4.2f} of Plotly.react)")
    print("slider release to every plot drawn (myelodysplasia 50/60 %), ms: total = server + drawing")
    print(f"  cold (first release)   {cold['ms']:7.0f} = {cold['serverMs']:5.0f} + {cold['drawMs']:5.0f}   goal 250")
    print(f"  warm (median of {args.releases:2d})    {statistics.median(t['ms'] for t in warm):7.0f} = "
          f"{statistics.median(t['serverMs'] for t in warm):5.0f} + {statistics.median(t['drawMs'] for t in warm):5.0f}"
          "   goal 200")
    print(f"cpu: {os.cpu_count()} cores, load average {os.getloadavg()[0]:.2f} at the end")
    return 0


if __name__ == "__main__":
    sys.exit(main())
