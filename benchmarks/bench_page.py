#!/usr/bin/env python3
"""The dashboard's drawing cost in headless Chromium, side by side in one run (issue 12).

    python benchmarks/bench_page.py [--repeats 15] [--releases 8] [--cold 4] [--before DIR]

Starts `pathogait serve` (2 workers, loopback) and Debian's Chromium (/usr/bin/chromium or PATHOGAIT_CHROMIUM)
through Playwright, opens myelodysplasia 50 % and prints:

* the median ms of redrawing a copy of the knee-angle plot with the figure of the other severity (50 and 60 %
  alternately, new objects each time), interleaved so that the ratios hold under load: by Plotly.react and by
  plot-base.draw (the same, after comparing the figure with the one drawn), and draw of an unchanged figure
  (skipped);
* slider release to the plots drawn, as the page records them in window.pathogait.timings: warm (50 and 60 %
  alternately, both in the server's cache: the page's own cost) and cold (severities no page asked before),
  split into server (request to answer parsed) and drawing; "visible" is the plots in the window drawn, "all"
  every plot (goals 200 ms warm, 250 ms cold); and the CPU time the browser's processes used from the release
  to the result drawn (paint and compositing included), which other loads on the machine do not inflate.

`--before DIR` serves another copy of frontend/ (e.g. `git archive cf29770 frontend | tar -x -C DIR`) from a
second server and measures both pages in the same run, releases interleaved, with the ratio after / before.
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
    'Plotly.react': gd => (i => { const f = fresh(i); return P.react(gd, f.data, f.layout); }),
    'plot-base.draw': gd => (i => { const f = fresh(i); return draw(gd, f.data, f.layout); }),
    'draw, same figure': gd => (i => { const f = fresh(0); return draw(gd, f.data, f.layout); }),
  };
  const times = {};
  const plots = {};
  for (const name of Object.keys(ways)) {
    const gd = document.createElement('div');
    gd.style.width = `${node.clientWidth}px`;
    gd.style.height = `${node.clientHeight}px`;
    document.body.prepend(gd);  // in the window: plot-base.draw defers plots out of sight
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
#: Severities (%) of the cold releases: none is asked before, by either page (each has its own server).
COLD = (41, 43, 47, 53, 57, 59, 61, 63, 67, 69, 71, 73, 77, 79, 81, 83)


def children() -> dict[int, list[int]]:
    """Process id → the ids of its children (from /proc)."""
    tree: dict[int, list[int]] = {}
    for stat in Path("/proc").glob("[0-9]*/stat"):
        try:
            fields = stat.read_text().rsplit(")", 1)[1].split()
        except OSError:
            continue
        tree.setdefault(int(fields[1]), []).append(int(stat.parent.name))
    return tree


def descendants(pid: int) -> set[int]:
    tree, found, todo = children(), set(), [pid]
    while todo:
        found.update(todo)
        todo = [c for p in todo for c in tree.get(p, [])]
    return found


def cpu_ms(root: int) -> float:
    """CPU time (user + system, ms) used so far by `root` and its live descendants (a browser: its renderer,
    GPU and utility processes): what a page costs, whatever the other processes on the machine wait for."""
    total = 0
    for pid in descendants(root):
        try:
            fields = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()
        except OSError:
            continue
        total += int(fields[11]) + int(fields[12])  # utime, stime (fields 14 and 15 of stat)
    return 1000 * total / os.sysconf("SC_CLK_TCK")


def release(page, severity: float, root: int | None = None) -> dict:
    """Release the severity slider at `severity`; the page's timing of that result, with ``cpuMs`` (the
    browser's CPU time from the release to the result drawn) when the browser's process id `root` is given."""
    renders = int(page.get_attribute("body", "data-renders"))
    start = cpu_ms(root) if root else None
    page.evaluate(RELEASE, severity)
    page.wait_for_function(RENDERED, arg=renders, timeout=300_000)
    timing = page.evaluate("window.pathogait.timings.at(-1)")
    return {**timing, "cpuMs": cpu_ms(root) - start} if root else timing


def open_page(browser, url: str):
    page = browser.new_page(viewport={"width": 1440, "height": 900})
    page.goto(url + "/?preset=myelodysplasia&severity=50")
    page.wait_for_function(RENDERED, arg=0, timeout=300_000)
    release(page, 60)
    release(page, 50)  # both in the server's cache
    return page


def launch(playwright):
    """A Chromium of its own (no renderer process shared with another page) and its process id."""
    before = descendants(os.getpid())
    browser = playwright.chromium.launch(executable_path=CHROMIUM, args=["--headless", "--no-sandbox", "--disable-gpu"])
    for pid in descendants(os.getpid()) - before:
        argv = Path(f"/proc/{pid}/cmdline").read_bytes().split(b"\0")
        if Path(argv[0].decode()).name == "chromium" and not any(a.startswith(b"--type=") for a in argv):
            return browser, pid  # the browser process, not one of its helpers
    raise SystemExit("cannot find the browser's process")


def median(timings: list[dict], key: str) -> float:
    """Median of `key` over `timings`; a page without visibleMs counts only once every plot is drawn: its
    visible plots are all of them."""
    return statistics.median(t.get(key, t["ms"]) if key == "visibleMs" else t[key] for t in timings)


def drawing(timings: list[dict]) -> list[dict]:
    """The drawing part (ms after the answer) of each release's visibleMs and ms."""
    return [{k: t.get(k, t["ms"]) - t["serverMs"] for k in ("visibleMs", "ms")} for t in timings]


def split(timings: list[dict]) -> str:
    """Medians: visible plots drawn and all plots drawn, server, drawing (per release); the browser's CPU."""
    med = lambda key: median(timings, key)
    drawn = lambda key: median(drawing(timings), key)
    return f"visible {med('visibleMs'):5.0f}, all {med('ms'):5.0f}; server {med('serverMs'):4.0f}; drawing " \
           f"visible {drawn('visibleMs'):4.0f}, all {drawn('ms'):4.0f}; browser CPU {med('cpuMs'):5.0f}"


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--repeats", type=int, default=15, help="Plotly.react calls per way")
    parser.add_argument("--releases", type=int, default=8, help="warm slider releases per page")
    parser.add_argument("--cold", type=int, default=4, help=f"cold slider releases per page (at most {len(COLD)})")
    parser.add_argument("--before", type=Path, help="a frontend/ folder to measure side by side (e.g. main's)")
    args = parser.parse_args()
    if not 1 <= args.repeats <= 100 or not 1 <= args.releases <= 50 or not 1 <= args.cold <= len(COLD):
        parser.error(f"--repeats must be in 1..100, --releases in 1..50 and --cold in 1..{len(COLD)}")
    if args.before and not (args.before / "index.html").is_file():
        parser.error(f"--before {args.before}: no index.html")
    from playwright.sync_api import sync_playwright

    print("command:", shlex.join(["python", *sys.argv]))
    folders = {"after": None, **({"before": args.before.resolve()} if args.before else {})}
    servers = {}
    try:
        for name, folder in folders.items():
            if folder:
                os.environ["PATHOGAIT_FRONTEND_DIR"] = str(folder)
            servers[name] = start_server(2)
            os.environ.pop("PATHOGAIT_FRONTEND_DIR", None)
        with sync_playwright() as playwright:
            browsers = {name: launch(playwright) for name in servers}
            pages = {name: open_page(browsers[name][0], url) for name, (_, url) in servers.items()}
            figures = []
            for severity in (60, 50):
                release(pages["after"], severity)
                figures.append(pages["after"].evaluate(FIGURE, "plot-angle-knee"))
            order = list(pages)
            warm = {name: [] for name in pages}
            cold = {name: [] for name in pages}
            for i in range(max(args.releases, args.cold)):
                for name in order if i % 2 else order[::-1]:  # who goes first alternates
                    root = browsers[name][1]
                    if i < args.cold:
                        cold[name].append(release(pages[name], COLD[i], root))
                    if i < args.releases:
                        warm[name].append(release(pages[name], 60 if i % 2 else 50, root))
            react = pages["after"].evaluate(REDRAW, [figures, args.repeats])
            for browser, _ in browsers.values():
                browser.close()
    finally:
        for process, _ in servers.values():
            process.send_signal(signal.SIGINT)
            process.wait(timeout=30)
    base = react["Plotly.react"]
    print(f"redrawing the knee-angle plot with the other severity's figure, median of {args.repeats} (interleaved):")
    for name, ms in react.items():
        print(f"  {name:26s} {ms:7.1f} ms  ({ms / base:4.2f} of Plotly.react)")
    print("slider release to plots drawn (myelodysplasia), median ms; goals 200 warm, 250 cold")
    for case, runs in (("warm", warm), ("cold", cold)):
        for name, timings in runs.items():
            print(f"  {case} {name:6s} (n = {len(timings):2d})  {split(timings)}")
        if "before" in runs:
            after, before = runs["after"], runs["before"]
            ratio = {key: median(after, key) / median(before, key) for key in ("visibleMs", "ms", "cpuMs")}
            drawn = {key: median(drawing(after), key) / median(drawing(before), key) for key in ("visibleMs", "ms")}
            print(f"  {case} after / before: total visible {ratio['visibleMs']:4.2f}, all {ratio['ms']:4.2f}; "
                  f"drawing visible {drawn['visibleMs']:4.2f}, all {drawn['ms']:4.2f}; browser CPU {ratio['cpuMs']:4.2f}")
    print(f"cpu: {os.cpu_count()} cores, load average {os.getloadavg()[0]:.2f} at the end")
    return 0


if __name__ == "__main__":
    sys.exit(main())
