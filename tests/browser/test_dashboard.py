"""The dashboard in a real browser against a real server: plots, phases, re-simulation on input, the fall
status, URL state, downloads, the stick figure and the severity sweep.

Every test waits for real simulations (seconds each, minutes on a loaded machine); test URLs ask for few
steps to keep them short. Screenshots go to artifacts/screenshots/.
"""

from __future__ import annotations

import csv
import io
import json
from urllib.parse import parse_qs, urlsplit

import pytest

pytestmark = pytest.mark.browser

#: Longest wait for a simulation to reach the page (ms): the simulator is slow on a loaded machine.
SIM_WAIT_MS = 600_000

ANGLE_PLOTS = ("plot-angle-hip", "plot-angle-knee", "plot-angle-ankle")
MOMENT_PLOTS = ("plot-moment-hip", "plot-moment-knee", "plot-moment-ankle")
PHASES = ("IC", "LR", "MSt", "TSt", "PSw", "ISw", "MSw", "TSw")
#: The normal gait, few steps (it converges within them).
NORMAL = "preset=normal&steps=10"
#: A case that fails: myelodysplasia beyond the paper's severity (under the default assumptions it walks up to
#: 110.9 % and fails at step 2 at 120 %, docs/assumptions.md).
FALLING = "preset=myelodysplasia&severity=120&steps=10"


def wait_rendered(page, count: int = 1, timeout: float = SIM_WAIT_MS) -> None:
    """Until the page has drawn `count` results and no request is in flight."""
    page.wait_for_function(
        "n => Number(document.body.dataset.renders) >= n && document.body.dataset.busy === 'false'",
        arg=count, timeout=timeout)


def open_dashboard(page, server: str, query: str) -> None:
    page.goto(f"{server}/?{query}")
    wait_rendered(page)


def traces(page, plot_id: str) -> list[dict]:
    return page.evaluate("""id => document.getElementById(id).data.map(t => ({
        meta: t.meta, name: t.name, y: Array.from(t.y || []).map(v => v === null ? null : Number(v))}))""", plot_id)


def annotations(page, plot_id: str) -> list[dict]:
    """The text on a plot: Plotly's annotations, then the labels drawn over it (plot-labels.js)."""
    return page.evaluate("""id => { const node = document.getElementById(id);
        return [...(node.layout.annotations || []).map(a => ({name: a.name, text: a.text})),
            ...[...node.querySelectorAll('.plot-label')].map(e => ({name: e.dataset.name, text: e.textContent}))]; }""",
                         plot_id)


def plotted(page) -> str:
    """Everything the six cycle plots draw, as one string to compare."""
    return json.dumps({pid: traces(page, pid) for pid in ANGLE_PLOTS + MOMENT_PLOTS})


def page_state(page) -> dict:
    return page.evaluate("JSON.parse(JSON.stringify(window.pathogait.state))")


def release_slider(page, value: float) -> None:
    """Drag the severity slider through a few values, then release it at `value` (input…, then change)."""
    page.evaluate("""v => {
        const s = document.getElementById('severity');
        for (const x of [Number(s.value) - 5, v + 5, v]) {
            s.value = String(x); s.dispatchEvent(new Event('input', {bubbles: true}));
        }
        s.dispatchEvent(new Event('change', {bubbles: true}));
    }""", value)


def test_page_loads_and_draws_the_angle_plots(page, server, screenshots):
    open_dashboard(page, server, NORMAL)
    assert page.errors == [], page.errors
    assert page.get_attribute("#status", "data-status").startswith("walking")
    for pid in ANGLE_PLOTS:
        metas = [t["meta"] for t in traces(page, pid)]
        for role in ("band-lower", "band", "reference-mean", "normal", "pathological"):
            assert role in metas, (pid, metas)
        for t in traces(page, pid):
            assert len(t["y"]) == 101 and any(v is not None for v in t["y"]), (pid, t["meta"])
    for pid in ANGLE_PLOTS + MOMENT_PLOTS:
        labels = [a["text"] for a in annotations(page, pid) if a["name"] == "phase-label"]
        assert labels == list(PHASES), (pid, labels)
        toe_off = [a["text"] for a in annotations(page, pid) if a["name"] == "toe-off-label"]
        assert {"TO human", "TO model"} <= set(toe_off), (pid, toe_off)
    for phase in PHASES:  # drawn as text over the plot
        assert page.locator(f"#plot-angle-knee .plot-label:visible:text-is('{phase}')").count() == 1
    legend = page.inner_text("#legend")
    assert "n = 42" in legend and "Model, normal gait" in legend
    assert "GPS" in page.inner_text("#summary-scores")
    assert page.locator("#plot-heatmap .hm").count() + page.locator("#plot-heatmap .heatmaplayer").count() > 0
    page.screenshot(path=screenshots / "main-normal.png", full_page=True)
    page.locator("#summary").screenshot(path=screenshots / "summary-normal.png")


def label_misplacements(page, plot_id: str) -> list:
    """The labels over a cycle plot that are not where Plotly's own axis puts their x (± 1.5 px) or that are
    shown outside the axis' range: each phase's name centred over it (right of its start if the phase is
    shorter than 4 %), its bottom on the plot's top edge or one row higher, and each toe-off label starting
    at its toe-off line (the result's toe-off percentages); [] if every label is placed so."""
    return page.evaluate("""id => {
        const node = document.getElementById(id), ax = node._fullLayout.xaxis, size = node._fullLayout._size;
        const box = node.getBoundingClientRect(), state = window.pathogait.state, result = window.pathogait.result;
        const toX = x => box.left + size.l + ax.l2p(x);
        const [lo, hi] = ax.range, inRange = x => x >= lo && x <= hi;
        const phases = (state.phases === 'model' && result.phases.model) || result.phases.standard;
        const toeOff = {'TO human': result.phases.human_toe_off_pct,
            'TO model': result.cycle.normal[state.side].toe_off_pct,
            'TO patho': result.cycle.legs[state.side].toe_off_pct};
        const wrong = [];
        for (const e of node.querySelectorAll('.plot-label')) {
            const r = e.getBoundingClientRect(), text = e.textContent;  // the label's box, as Plotly anchors it
            const i = phases.findIndex(p => p.name === text);
            const p = phases[i];
            const narrow = p && p.end_pct - p.start_pct < 4;
            const x = p ? (narrow ? p.start_pct : (p.start_pct + p.end_pct) / 2) : toeOff[text];
            const shown = r.width > 0;
            if (shown !== inRange(x)) { wrong.push([text, 'shown', shown, x]); continue; }
            if (!shown) continue;
            const at = p ? (narrow ? r.right : r.left + r.width / 2) : r.left;
            if (Math.abs(at - toX(x)) > 1.5) wrong.push([text, 'x', at, toX(x)]);
            const row = i % 2 ? Math.ceil(1.4 * parseFloat(getComputedStyle(e).fontSize)) : 0;  // palette.phaseRowPx
            if (p && Math.abs(r.bottom - (box.top + size.t - row)) > 1.5) wrong.push([text, 'y', r.bottom, size.t]);
        }
        return wrong;
    }""", plot_id)


def test_phase_labels_follow_the_result_and_the_zoom(page, server):
    """The phase and toe-off labels (drawn over the plots, not by Plotly) are the result's, where Plotly's axis
    puts them, after a severity change (the pathological toe-off moves), with the model's phase timing, after
    a zoom of the x axis (those off its range hidden, as Plotly hides annotations) and once it is undone."""
    open_dashboard(page, server, "preset=poliomyelitis&severity=30&steps=10")
    toe_off = "window.pathogait.result.cycle.legs[window.pathogait.state.side].toe_off_pct"
    first = page.evaluate(toe_off)
    release_slider(page, 70)
    wait_rendered(page, 2)
    assert abs(page.evaluate(toe_off) - first) > 1  # 50.4 and 54.5 % today
    for pid in ANGLE_PLOTS + MOMENT_PLOTS:
        page.locator(f"#{pid}").scroll_into_view_if_needed()
        page.wait_for_timeout(200)  # the plots out of the window are drawn once in view
        assert [a["text"] for a in annotations(page, pid) if a["name"] == "phase-label"] == list(PHASES), pid
        assert label_misplacements(page, pid) == [], pid
    page.select_option("#phases", "model")
    page.wait_for_timeout(300)
    model = page.evaluate("window.pathogait.result.phases.model.map(p => p.start_pct)")
    assert model != page.evaluate("window.pathogait.result.phases.standard.map(p => p.start_pct)")
    assert label_misplacements(page, "plot-angle-knee") == []
    page.evaluate("Plotly.relayout('plot-angle-knee', {'xaxis.range': [30, 95]})")
    assert label_misplacements(page, "plot-angle-knee") == []
    assert page.locator("#plot-angle-knee .plot-label:visible").count() < len(PHASES) + 3
    page.evaluate("Plotly.relayout('plot-angle-knee', {'xaxis.range': [0, 100]})")
    assert page.locator("#plot-angle-knee .plot-label:visible").count() == len(PHASES) + 3
    assert label_misplacements(page, "plot-angle-knee") == []
    assert page.errors == [], page.errors


def test_changing_preset_and_severity_resimulates(page, server, screenshots, timing_log):
    open_dashboard(page, server, NORMAL)
    before = plotted(page)
    renders = int(page.get_attribute("body", "data-renders"))
    page.select_option("#preset", "myelodysplasia")  # starts a simulation at the preset's default severity
    assert page.get_attribute("body", "data-busy") == "true"
    release_slider(page, 50)  # supersedes it
    wait_rendered(page, renders + 1)
    state = page.evaluate("window.pathogait.result.input")
    assert (state["preset"], state["severity_pct"]) == ("myelodysplasia", 50)
    assert "preset=myelodysplasia" in page.url and "severity=50" in page.url
    assert plotted(page) != before
    assert page.errors == [], page.errors
    last = page.evaluate("window.pathogait.timings.at(-1)")
    timing_log(what="slider release to plots drawn", ms=round(last["ms"]), visible_ms=round(last["visibleMs"]),
               server_ms=round(last["serverMs"]), draw_ms=round(last["drawMs"]), preset="myelodysplasia",
               severity=50, status=last["status"], cache="cold")
    # the superseded 100 % and then 50 % again come from the server's cache: the page's own overhead
    release_slider(page, 100)
    wait_rendered(page, renders + 2)
    release_slider(page, 50)
    wait_rendered(page, renders + 3)
    cached = page.evaluate("window.pathogait.timings.at(-1)")
    timing_log(what="slider release to plots drawn", ms=round(cached["ms"]), visible_ms=round(cached["visibleMs"]),
               server_ms=round(cached["serverMs"]), draw_ms=round(cached["drawMs"]), preset="myelodysplasia",
               severity=50, status=cached["status"], cache="warm")
    page.screenshot(path=screenshots / "main-myelodysplasia-50.png", full_page=True)


def test_plots_in_view_are_drawn_before_those_out_of_view(page, server):
    """A new result draws the plots in the window first, then the others, each with that result (timings:
    visibleMs when those in view are drawn, ms when all are). Scrolled down to the heat map, it goes first."""
    open_dashboard(page, server, "preset=myelodysplasia&severity=50&steps=10")
    page.evaluate("""() => { const react = window.Plotly.react; window.drawn = [];
        window.Plotly.react = (gd, ...rest) => {
            window.drawn.push({id: gd.id, inView: gd.getBoundingClientRect().top < innerHeight
                && gd.getBoundingClientRect().bottom > 0});
            return react(gd, ...rest); }; }""")
    page.evaluate("document.getElementById('plot-heatmap').scrollIntoView()")
    page.wait_for_timeout(200)  # the plots' visibility is reported with the next frame
    before = {pid: page.evaluate("id => JSON.stringify(document.getElementById(id).data)", pid)
              for pid in ("plot-heatmap", *ANGLE_PLOTS)}
    renders = int(page.get_attribute("body", "data-renders"))
    release_slider(page, 60)
    wait_rendered(page, renders + 1)
    drawn = page.evaluate("window.drawn")
    assert {d["id"] for d in drawn} >= {*ANGLE_PLOTS, *MOMENT_PLOTS, "plot-heatmap"}, drawn
    seen = [d["inView"] for d in drawn]
    assert seen == sorted(seen, reverse=True), drawn  # every plot in view before any out of it
    assert drawn[0]["id"] == "plot-heatmap" and not any(d["inView"] for d in drawn if d["id"] in ANGLE_PLOTS)
    for pid, data in before.items():
        assert page.evaluate("id => JSON.stringify(document.getElementById(id).data)", pid) != data, pid
    last = page.evaluate("window.pathogait.timings.at(-1)")
    assert last["severity"] == 60 and 0 < last["visibleMs"] <= last["ms"], last
    assert page.errors == [], page.errors


def test_only_a_slow_wait_spins_and_dims(page, server):
    """A cached answer replaces the plots without the spinner or the dimming; a wait of more than 300 ms
    (here an answer held back 1.5 s) shows both, until its result is drawn."""
    open_dashboard(page, server, "preset=myelodysplasia&severity=50&steps=10")
    release_slider(page, 60)
    wait_rendered(page, 2)  # both severities now in the server's cache
    page.evaluate("""() => { window.slowSeen = [];
        const note = () => window.slowSeen.push(document.getElementById('plots').classList.contains('stale')
            + ' ' + document.getElementById('busy').classList.contains('slow'));
        new MutationObserver(note).observe(document.getElementById('plots'), {attributes: true});
        new MutationObserver(note).observe(document.getElementById('busy'), {attributes: true}); }""")
    release_slider(page, 50)
    wait_rendered(page, 3)
    assert not any("true" in seen for seen in page.evaluate("window.slowSeen"))

    def held_back(route):
        page.wait_for_timeout(1500)
        route.continue_()

    page.route("**/api/simulate", held_back)
    page.evaluate("window.slowSeen = []")
    release_slider(page, 60)
    wait_rendered(page, 4)
    seen = page.evaluate("window.slowSeen")
    assert "true true" in seen and seen[-1] == "false false", seen  # both on while it waited, off once drawn
    assert page.errors == [], page.errors


def test_a_falling_case_shows_the_fall_status(page, server, screenshots):
    open_dashboard(page, server, FALLING)
    status = page.get_attribute("#status", "data-status")
    assert status in ("fell", "failed"), status
    headline = page.inner_text("#status-headline")
    assert " at step " in headline and ("Falls" in headline or "Fails" in headline), headline
    cause = page.evaluate("window.pathogait.result.failure.message")
    assert cause in page.inner_text("#status")
    if page.evaluate("window.pathogait.result.cycle") is None:
        # issue 13: what was simulated, on a time axis up to the failure (not empty plots)
        assert [t["meta"] for t in traces(page, "plot-angle-hip")] == ["timeline"]
        assert "failure" in [a["name"] for a in annotations(page, "plot-angle-hip")]
        assert page.is_disabled("#download-csv")
    assert page.errors == [], page.errors
    page.screenshot(path=screenshots / "main-falling.png", full_page=True)


def test_url_state_round_trips(page, server):
    query = "preset=poliomyelitis&severity=30&side=left&steps=2"
    page.goto(f"{server}/?{query}")
    page.wait_for_function("window.pathogait.booted")
    page.select_option("#reference", "schwartz2008-children-free")
    page.select_option("#phases", "model")
    page.check("#other-leg")
    page.click("#advanced summary")
    page.fill("#gait-clearance", "0.06")
    page.dispatch_event("#gait-clearance", "change")
    page.click("#custom-add")
    row = page.locator(".custom-row").first
    row.locator("[data-field=joint]").select_option("knee")
    row.locator("[data-field=kind]").select_option("max_torque_nm")
    row.locator("[data-field=value]").fill("25")
    row.locator("[data-field=value]").dispatch_event("change")
    page.select_option("#heat-unit", "sd")
    state = page_state(page)
    url = page.url
    q = parse_qs(urlsplit(url).query)
    assert q["preset"] == ["poliomyelitis"] and q["severity"] == ["30"] and q["side"] == ["left"]
    assert q["ref"] == ["schwartz2008-children-free"] and q["phases"] == ["model"] and q["other"] == ["1"]
    assert q["hm"] == ["0.06"] and q["steps"] == ["2"] and q["heat"] == ["sd"]
    assert q["mod"] == ["knee_extensor_right_max_torque_nm_25"]

    fresh = page.context.new_page()
    try:
        fresh.goto(url)
        fresh.wait_for_function("window.pathogait.booted")
        assert page_state(fresh) == state
        assert fresh.input_value("#preset") == "poliomyelitis"
        assert fresh.input_value("#severity") == "30"
        assert fresh.input_value("#side") == "left"
        assert fresh.input_value("#reference") == "schwartz2008-children-free"
        assert fresh.is_checked("#other-leg")
        assert fresh.input_value("#gait-clearance") == "0.06"
        assert fresh.locator(".custom-row [data-field=kind]").input_value() == "max_torque_nm"
        assert fresh.get_attribute("#advanced", "open") is not None
        assert fresh.url == url
    finally:
        fresh.close()


def test_downloads_are_valid_files(page, server, downloads_dir):
    open_dashboard(page, server, NORMAL)
    with page.expect_download() as info:
        page.click("#download-csv")
    csv_path = downloads_dir / info.value.suggested_filename
    info.value.save_as(csv_path)
    rows = list(csv.DictReader(io.StringIO(csv_path.read_text())))
    assert len(rows) == 101
    assert float(rows[0]["percent"]) == 0 and float(rows[-1]["percent"]) == 100
    assert "right_knee_flexion_deg" in rows[0] and "left_ankle_moment_nm" in rows[0]
    float(rows[50]["right_knee_flexion_deg"])

    with page.expect_download() as info:
        page.click("#download-json")
    data = json.loads(info.value.path().read_text())
    assert data["status"].startswith("walking") and len(data["cycle"]["percent"]) == 101
    assert info.value.suggested_filename.endswith(".json")

    for button in ("#plot-angle-knee", "#plot-moment-hip"):
        card = page.locator(".plot-card", has=page.locator(button))
        with page.expect_download() as info:
            card.locator("figcaption button").click()
        assert info.value.path().read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
        assert info.value.suggested_filename.endswith(".png")
    with page.expect_download() as info:
        page.click("#png-heatmap")
    assert info.value.path().read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert page.errors == [], page.errors


def test_stick_figure_plays_scrubs_and_names_the_phase(page, server, screenshots):
    open_dashboard(page, server, NORMAL)
    scrub = page.locator("#stick-scrub")
    scrub.focus()
    page.keyboard.press("End")
    page.evaluate("s => { s.value = '70'; s.dispatchEvent(new Event('input', {bubbles: true})); }",
                  scrub.element_handle())
    caption = page.inner_text("#stick-caption")
    assert caption.startswith("70 %") and "ISw" in caption and "initial swing" in caption, caption
    hip_before = page.get_attribute("#stick-svg polyline.torso", "points")
    page.click("#stick-play")
    assert page.get_attribute("#stick-play", "aria-pressed") == "true"
    page.wait_for_function(f"document.querySelector('#stick-svg polyline.torso').getAttribute('points') "
                           f"!== {json.dumps(hip_before)}", timeout=10_000)
    page.click("#stick-play")
    assert page.get_attribute("#stick-play", "aria-pressed") == "false"
    scrub.focus()
    page.keyboard.press("Home")
    assert page.inner_text("#stick-caption").startswith("0 %")
    page.locator("#stick").screenshot(path=screenshots / "stick-figure.png")


def test_severity_sweep_plots_gps_effort_and_threshold(page, server, screenshots):
    open_dashboard(page, server, "preset=myelodysplasia&severity=50&steps=10&sw_from=0&sw_to=120&sw_step=50")
    # record every state and progress text the sweep passes through (a fast sweep may finish between polls)
    page.evaluate("""() => {
        window.sweepSeen = [];
        const section = document.getElementById('sweep'), text = document.getElementById('sweep-progress-text');
        const note = () => window.sweepSeen.push(section.dataset.state + ' | ' + text.textContent);
        new MutationObserver(records => records.forEach(r => window.sweepSeen.push((r.oldValue || '') + ' |')))
            .observe(section, {attributes: true, attributeFilter: ['data-state'], attributeOldValue: true});
        new MutationObserver(note).observe(text, {childList: true, characterData: true, subtree: true});
    }""")
    page.click("#sweep-run")
    page.wait_for_function("document.getElementById('sweep').dataset.state === 'done'", timeout=SIM_WAIT_MS)
    seen = page.evaluate("window.sweepSeen")
    assert any(entry.startswith("running |") for entry in seen), seen  # it showed a running state
    assert any("running" in entry and "severities" in entry for entry in seen), seen  # with progress text
    assert page.evaluate("document.getElementById('sweep-progress').value") == 4  # 0, 50, 100, 120
    assert "4 severities simulated" in page.inner_text("#sweep-progress-text")
    gps = {t["meta"]: t for t in traces(page, "plot-sweep-gps")}
    failed = page.evaluate("document.getElementById('plot-sweep-gps').data.find(t => t.meta === 'failed').x.length")
    assert len(gps["gps"]["y"]) + failed == 4 and failed >= 1
    effort = [t["meta"] for t in traces(page, "plot-sweep-effort")]
    assert {"effort-total", "effort-hip", "effort-knee", "effort-ankle"} <= set(effort)
    assert page.inner_text("#sweep-threshold").startswith("Walkable threshold:")
    assert "sweep=1" in page.url
    page.locator("#sweep").screenshot(path=screenshots / "severity-sweep.png")
    # a click on a walking point (inside the plot area, not 50 % already shown) opens it in the main view
    renders = int(page.get_attribute("body", "data-renders"))
    page.locator("#plot-sweep-gps").scroll_into_view_if_needed()
    target, x, y = page.evaluate("""() => {
        const gd = document.getElementById('plot-sweep-gps'), xa = gd._fullLayout.xaxis, ya = gd._fullLayout.yaxis;
        const t = gd.data.find(d => d.meta === 'gps'), box = gd.getBoundingClientRect();
        const i = t.x.findLastIndex(v => v > 0 && v !== 50);
        return [t.x[i], box.left + xa._offset + xa.l2p(t.x[i]), box.top + ya._offset + ya.l2p(t.y[i])];
    }""")
    page.mouse.move(x, y)
    page.mouse.click(x, y)
    wait_rendered(page, renders + 1, timeout=120_000)  # the point was simulated (cached) by the sweep
    assert page.input_value("#severity") == f"{target:g}" and f"severity={target:g}" in page.url
    assert page.errors == [], page.errors


def test_controls_are_labelled_and_keyboard_reachable_and_projector_mode(page, server, screenshots):
    open_dashboard(page, server, "preset=myelodysplasia&severity=50&steps=10")  # simulated (cached) above
    unlabelled = page.evaluate("""() => [...document.querySelectorAll('input, select, button')]
        .filter(e => !e.closest('.modebar'))
        .filter(e => !(e.labels && e.labels.length) && !e.getAttribute('aria-label') && !e.textContent.trim())
        .map(e => e.id || e.outerHTML.slice(0, 60))""")
    assert unlabelled == [], unlabelled
    reached = set()
    for _ in range(40):
        page.keyboard.press("Tab")
        reached.add(page.evaluate("document.activeElement.id"))
    assert {"preset", "severity", "side", "reference"} <= reached, reached
    page.click("#projector")
    assert page.get_attribute("#projector", "aria-pressed") == "true" and "big=1" in page.url
    assert page.evaluate("getComputedStyle(document.documentElement).fontSize") == "19px"
    page.wait_for_timeout(500)
    page.screenshot(path=screenshots / "main-projector.png")
    assert page.errors == [], page.errors


def test_out_of_range_input_is_flagged_and_not_sent(page, server):
    open_dashboard(page, server, NORMAL)
    renders = page.get_attribute("body", "data-renders")
    page.click("#advanced summary")
    page.fill("#gait-speed", "5")  # Vp must be within [0.2, 3.0] m/s
    page.dispatch_event("#gait-speed", "change")
    assert page.get_attribute("#gait-speed", "aria-invalid") == "true"
    assert "out of range" in page.inner_text("#form-error")
    assert page.get_attribute("body", "data-busy") == "false"
    assert "vp=1.4" in page.url  # the state (and the link) keep the last valid value
    page.fill("#gait-speed", "1.4")
    page.dispatch_event("#gait-speed", "change")
    assert page.get_attribute("#gait-speed", "aria-invalid") == "false" and page.inner_text("#form-error") == ""
    wait_rendered(page, int(renders) + 1)
    assert page.errors == [], page.errors
