"""Teaching views in a real browser against a real server: pinned scenarios (overlay, URL round trip, the
paper's Figure 5), a measured gait from CSV (good and bad files), the closest simulated pathology, readable
moments, the printed case sheet and an axe-core audit (WCAG 2 A/AA). No console errors anywhere.

axe-core 4.10.3 is vendored (tests/browser/vendor/, MPL-2.0, with its licences): the audit then runs offline
and the version is pinned by the file itself, with no npm step in .ci/run.
"""

from __future__ import annotations

import csv
import io
import json
import urllib.request
from pathlib import Path
from urllib.parse import parse_qs, urlsplit

import pytest

from test_dashboard import ANGLE_PLOTS, MOMENT_PLOTS, SIM_WAIT_MS, open_dashboard, release_slider, traces, wait_rendered

pytestmark = pytest.mark.browser

AXE = Path(__file__).parent / "vendor" / "axe-4.10.3.min.js"
WCAG = ["wcag2a", "wcag2aa", "wcag21a", "wcag21aa"]
POLIO = "preset=poliomyelitis&severity=60&steps=10"
EXAMPLE = "/api/references/fukuchi2018-adults/subjects/WBDS01.csv"
PLOTS = ANGLE_PLOTS + MOMENT_PLOTS


def pins_ready(page, count: int) -> None:
    """Until `count` scenarios are pinned and none is still simulating."""
    page.wait_for_function(
        """n => document.querySelectorAll('#pin-list li').length === n
               && !document.getElementById('pin-list').textContent.includes('simulating')""",
        arg=count, timeout=SIM_WAIT_MS)
    page.wait_for_function("n => document.getElementById('plot-angle-knee').data.filter(t => t.meta === 'pin')"
                           ".length === n", arg=count, timeout=SIM_WAIT_MS)


def styles(page, plot_id: str, meta: str) -> list[dict]:
    return page.evaluate("""([id, meta]) => document.getElementById(id).data.filter(t => t.meta === meta)
        .map(t => ({name: t.name, color: t.line.color, dash: t.line.dash}))""", [plot_id, meta])


def example_csv(server: str) -> str:
    with urllib.request.urlopen(server + EXAMPLE, timeout=30) as response:
        return response.read().decode()


def upload(page, name: str, text: str) -> None:
    page.set_input_files("#measured-file", files=[{"name": name, "mimeType": "text/csv", "buffer": text.encode()}])
    page.wait_for_function("name => document.getElementById('measured-note').textContent.startsWith(name)",
                           arg=name, timeout=60_000)


def edited(text: str, row: int, column: str, value: str) -> str:
    """The CSV with data row `row` (from 1) of `column` set to `value`."""
    rows = list(csv.DictReader(io.StringIO(text)))
    rows[row - 1][column] = value
    out = io.StringIO()
    writer = csv.DictWriter(out, fieldnames=list(rows[0]), lineterminator="\n")
    writer.writeheader()
    writer.writerows(rows)
    return out.getvalue()


def axe_violations(page) -> list[dict]:
    page.add_script_tag(path=str(AXE))
    return page.evaluate("""tags => axe.run(document, {runOnly: {type: 'tag', values: tags}}).then(r =>
        r.violations.map(v => ({id: v.id, nodes: v.nodes.map(n => n.target.join(' '))})))""", WCAG)


def test_pinned_scenarios_overlay_every_plot_and_round_trip_through_the_url(page, server, browser_context,
                                                                            screenshots):
    open_dashboard(page, server, "preset=poliomyelitis&severity=30&steps=10")
    page.click("#pin")
    pins_ready(page, 1)
    page.select_option("#preset", "myelodysplasia")
    wait_rendered(page, 2)
    page.click("#pin")
    pins_ready(page, 2)
    for pid in PLOTS:
        pinned = styles(page, pid, "pin")
        live = styles(page, pid, "pathological")
        assert [p["name"] for p in pinned] == ["Pinned: Poliomyelitis 30 % — right leg",
                                               "Pinned: Myelodysplasia 100 % — right leg"], pid
        looks = {(s["color"], s["dash"]) for s in pinned + live + styles(page, pid, "normal")}
        assert len(looks) == 4 and len({s["dash"] for s in pinned + live}) == 3, pid
    # the pinned myelodysplasia is the live one: the same curve
    knee = {t["meta"] + t["name"]: t["y"] for t in traces(page, "plot-angle-knee")}
    assert knee["pinPinned: Myelodysplasia 100 % — right leg"] == knee["pathologicalModel, Myelodysplasia 100 % — right leg"]
    columns = page.eval_on_selector_all("#side-by-side-table thead th", "ths => ths.map(t => t.textContent)")
    assert columns == ["Measure", "Live", "Pinned: Poliomyelitis 30 % — right leg",
                       "Pinned: Myelodysplasia 100 % — right leg"]
    assert page.locator("#side-by-side-heatmaps .plot-heatmap").count() == 3
    legend = page.locator("#legend").inner_text()
    assert "Pinned: Poliomyelitis 30 %" in legend
    page.screenshot(path=str(screenshots / "scenarios-pinned.png"), full_page=True)

    url = page.url
    assert len(parse_qs(urlsplit(url).query)["pin"]) == 2
    other = browser_context.new_page()
    other_errors = []
    other.on("console", lambda m: other_errors.append(m.text) if m.type == "error" else None)
    other.goto(url)
    wait_rendered(other)
    pins_ready(other, 2)
    for pid in PLOTS:
        assert traces(other, pid) == traces(page, pid), pid
    other.close()
    assert other_errors == []

    page.click("#pin-list li:first-child button:has-text('Remove')")
    pins_ready(page, 1)
    assert len(parse_qs(urlsplit(page.url).query)["pin"]) == 1
    assert page.errors == [], page.errors


def test_a_pins_heat_map_is_not_redrawn_when_only_the_live_scenario_changes(page, server):
    """A severity change redraws the live scenario's heat maps (its own and its column side by side) with the new
    result, and leaves the pinned scenario's heat map as it was drawn (the same node, no Plotly call)."""
    open_dashboard(page, server, POLIO)
    page.click("#pin")
    pins_ready(page, 1)
    page.wait_for_function("document.getElementById('heat-scenario-1')?.data?.[0]?.z", timeout=SIM_WAIT_MS)
    page.wait_for_timeout(500)  # the plots out of the window are drawn after those in it
    page.evaluate("""() => { const react = window.Plotly.react; window.drawn = [];
        window.Plotly.react = (gd, ...rest) => { window.drawn.push(gd.id); return react(gd, ...rest); };
        document.getElementById('heat-scenario-1').dataset.kept = 'yes'; }""")
    z = "id => JSON.stringify(document.getElementById(id).data[0].z)"
    before = {i: page.evaluate(z, i) for i in ("heat-scenario-0", "heat-scenario-1")}
    renders = int(page.get_attribute("body", "data-renders"))
    release_slider(page, 70)
    wait_rendered(page, renders + 1)
    page.wait_for_timeout(300)  # the heat maps out of the window are drawn after those in it
    drawn = page.evaluate("window.drawn")
    assert {"plot-heatmap", "heat-scenario-0"} <= set(drawn) and "heat-scenario-1" not in drawn, drawn
    assert page.evaluate(z, "heat-scenario-0") != before["heat-scenario-0"]
    assert page.evaluate(z, "heat-scenario-1") == before["heat-scenario-1"]
    assert page.get_attribute("#heat-scenario-1", "data-kept") == "yes"
    assert page.locator("#side-by-side-heatmaps .plot-heatmap").count() == 2
    assert page.errors == [], page.errors


def test_no_more_than_four_pins(page, server):
    open_dashboard(page, server, "preset=poliomyelitis&severity=10&steps=10")
    for severity in (10, 20, 30, 40):
        if severity != 10:
            page.evaluate("v => { const s = document.getElementById('severity'); s.value = String(v);"
                          " s.dispatchEvent(new Event('change', {bubbles: true})); }", severity)
        page.click("#pin")
    pins_ready(page, 4)
    assert page.is_disabled("#pin")
    assert len({s["color"] for s in styles(page, "plot-angle-hip", "pin")}) == 4
    assert page.errors == [], page.errors


def test_figure_5_in_one_click(page, server, screenshots):
    open_dashboard(page, server, "steps=10")
    page.click("#figure5")
    page.wait_for_function("document.getElementById('pin-note').textContent.startsWith('Figure 5: Poliomyelitis')",
                           timeout=SIM_WAIT_MS)
    wait_rendered(page, 2)
    pins_ready(page, 1)
    state = page.evaluate("window.pathogait.state")
    assert state["preset"] == "poliomyelitis"
    for pid in ("plot-moment-knee", "plot-moment-hip"):
        metas = [t["meta"] for t in traces(page, pid)]
        assert "pathological" in metas and "pin" in metas and "normal" in metas
        assert styles(page, pid, "pin")[0]["name"].startswith("Pinned: Poliomyelitis with stance-knee hyperextension")
    page.screenshot(path=str(screenshots / "scenarios-figure5.png"), full_page=True)
    assert page.errors == [], page.errors


def test_a_measured_gait_is_plotted_and_scored_and_bad_files_are_named(page, server, screenshots):
    open_dashboard(page, server, POLIO)
    text = example_csv(server)
    for name, bad, words in [
        ("nan.csv", edited(text, 13, "knee_flexion_deg", "abc"), ["knee_flexion_deg", "row 13", "not a number"]),
        ("order.csv", edited(text, 42, "percent", "40"), ["percent", "row 42", "does not increase"]),
        ("big.csv", edited(text, 70, "hip_flexion_deg", "130"), ["hip_flexion_deg", "row 70", "beyond ±120"]),
        ("short.csv", "\n".join(text.splitlines()[:61]), ["60 rows"]),
    ]:
        upload(page, name, bad)
        note = page.inner_text("#measured-note")
        assert "was not added" in note and all(w in note for w in words), note
        assert "form-error" in page.get_attribute("#measured-note", "class")
        assert not [t for t in traces(page, "plot-angle-knee") if t["meta"] == "measured"]
    # the browser logs each refused upload (HTTP 422) as a failed resource: those, and nothing else
    assert page.errors == ["console.error: Failed to load resource: the server responded with a status of 422 "
                           "(Unprocessable Entity)"] * 4, page.errors
    page.errors.clear()

    upload(page, "WBDS01.csv", text)
    wait_rendered(page)
    page.wait_for_function("document.getElementById('plot-moment-ankle').data.some(t => t.meta === 'measured')")
    rows = list(csv.DictReader(io.StringIO(text)))
    for pid, column, factor in [("plot-angle-knee", "knee_flexion_deg", 1), ("plot-moment-hip", "hip_moment_nm_kg", 40)]:
        measured = [t for t in traces(page, pid) if t["meta"] == "measured"]
        assert len(measured) == 1
        assert measured[0]["y"] == pytest.approx([float(r[column]) * factor for r in rows])
    request = urllib.request.Request(server + "/api/score", data=json.dumps(
        {"curves": {k: [float(r[k]) for r in rows] for k in rows[0]}}).encode(),
        headers={"Content-Type": "application/json"})
    with urllib.request.urlopen(request, timeout=30) as response:
        score = json.load(response)
    cells = page.eval_on_selector_all("#side-by-side-table tbody tr", "trs => trs.map(tr => Array.from("
                                      "tr.children).map(c => c.textContent))")
    gps = next(r for r in cells if r[0] == "Sagittal GPS (°)")
    assert gps[-1] == f"{score['reference']['sagittal_gps']:.1f}"
    percentile = next(r for r in cells if r[0] == "GPS percentile (adults)")
    assert percentile[-1] == f"{score['percentile']['percentile']:.0f}"
    assert page.locator("#side-by-side-heatmaps .plot-heatmap").count() == 2
    assert "Measured: WBDS01.csv" in page.inner_text("#legend")
    assert "WBDS01" not in page.url  # the measured gait stays in the page
    page.screenshot(path=str(screenshots / "scenarios-measured.png"), full_page=True)
    page.click("#measured-remove")
    assert not [t for t in traces(page, "plot-angle-knee") if t["meta"] == "measured"]
    assert page.errors == [], page.errors


def test_the_closest_simulated_pathology_table_opens_a_row(page, server, screenshots):
    open_dashboard(page, server, "steps=10")
    upload(page, "WBDS01.csv", example_csv(server))
    page.click("#fit-run")
    page.wait_for_function("document.getElementById('fit').dataset.state === 'done'", timeout=SIM_WAIT_MS)
    rows = page.eval_on_selector_all("#fit-table tbody tr", "trs => trs.map(tr => Array.from(tr.children)"
                                     ".map(c => c.textContent))")
    assert [r[0] for r in rows] == ["1", "2", "3", "4"]
    distances = [float(r[3]) for r in rows]
    assert distances == sorted(distances) and all(d > 0 for d in distances)
    assert page.inner_text("#fit-note")
    page.screenshot(path=str(screenshots / "scenarios-fit.png"), full_page=True)
    first = page.evaluate("Array.from(document.querySelectorAll('#fit-table tbody tr')).findIndex("
                          "tr => !tr.querySelector('button').disabled && !tr.children[2].textContent.includes('–'))")
    assert first >= 0
    page.locator("#fit-table tbody tr").nth(first).locator("button").click()
    wait_rendered(page, 2)
    state = page.evaluate("window.pathogait.state")
    assert state["preset"] != "normal" and state["severity"] == round(float(rows[first][2]))
    assert state["maxSteps"] == 40  # the fit's own step limit, not the page's 10
    assert page.errors == [], page.errors


def test_moment_axes_hold_the_band_and_mark_clipped_samples(page, server, screenshots):
    open_dashboard(page, server, POLIO)
    for pid in MOMENT_PLOTS:
        data = traces(page, pid)
        axis = page.evaluate("id => document.getElementById(id).layout.yaxis.range", pid)
        band = next(t["y"] for t in data if t["meta"] == "band")
        lower = next(t["y"] for t in data if t["meta"] == "band-lower")
        assert min(v for v in lower if v is not None) >= axis[0] and max(v for v in band if v is not None) <= axis[1]
        model = [v for t in data if t["meta"] in ("pathological", "normal") for v in t["y"] if v is not None]
        outside = [v for v in model if not axis[0] <= v <= axis[1]]
        assert len(outside) <= 0.05 * len(model) + 1, pid  # the bulk of the model curve is on the plot
        marks = [t for t in data if t["meta"] == "clipped"]
        assert sum(len(t["y"]) for t in marks) == len(outside), pid
        assert all(v in axis for t in marks for v in t["y"])
    assert any(t["meta"] == "clipped" for t in traces(page, "plot-moment-ankle"))  # the post-impact spike
    page.screenshot(path=str(screenshots / "moments-readable.png"), full_page=True)
    page.click("#moment-range")
    page.wait_for_function("document.getElementById('moment-range').getAttribute('aria-pressed') === 'true'")
    page.wait_for_function("!document.getElementById('plot-moment-ankle').data.some(t => t.meta === 'clipped')")
    full = page.evaluate("document.getElementById('plot-moment-ankle').layout.yaxis.range")
    model = [v for t in traces(page, "plot-moment-ankle") if t["meta"] in ("pathological", "normal")
             for v in t["y"] if v is not None]
    assert full[0] <= min(model) and full[1] >= max(model)
    assert page.errors == [], page.errors


def test_the_case_sheet_prints_on_a4(page, server, screenshots, tmp_path):
    open_dashboard(page, server, POLIO + "&pin=" + "preset%3Dpoliomyelitis%26severity%3D30%26steps%3D10")
    pins_ready(page, 1)
    page.emulate_media(media="print")
    page.wait_for_timeout(500)
    assert not page.is_visible("#controls") and not page.is_visible("#sweep")
    sheet = page.inner_text("#print-inputs")
    assert "Poliomyelitis 60 % — right leg" in sheet and "Pinned 1" in sheet and "Poliomyelitis 30 %" in sheet
    for pid in PLOTS:
        assert page.is_visible(f"#{pid}")
    page.wait_for_function("""() => Array.from(document.querySelectorAll('.plot-card .main-svg')).every(
        svg => svg.getBoundingClientRect().right <= document.getElementById('main').getBoundingClientRect().right + 1)""",
                           timeout=30_000)
    assert page.is_visible("#side-by-side-table")
    pdf = page.pdf(format="A4", print_background=True)
    (tmp_path / "sheet.pdf").write_bytes(pdf)
    assert pdf.startswith(b"%PDF") and pdf.count(b"/Type /Page") - pdf.count(b"/Type /Pages") >= 2
    page.screenshot(path=str(screenshots / "case-sheet-print.png"), full_page=True)
    page.emulate_media(media="screen")
    assert page.errors == [], page.errors


def test_axe_finds_no_wcag_a_or_aa_violation(page, server):
    open_dashboard(page, server, POLIO)
    assert axe_violations(page) == []
    page.click("#pin")
    pins_ready(page, 1)
    upload(page, "WBDS01.csv", example_csv(server))
    page.click("#fit-run")
    page.wait_for_function("document.getElementById('fit').dataset.state === 'done'", timeout=SIM_WAIT_MS)
    page.fill("#sweep-from", "0")
    page.fill("#sweep-to", "20")
    page.fill("#sweep-step", "10")
    page.click("#sweep-run")
    page.wait_for_function("document.getElementById('sweep').dataset.state === 'done'", timeout=SIM_WAIT_MS)
    assert axe_violations(page) == []
    assert page.errors == [], page.errors
