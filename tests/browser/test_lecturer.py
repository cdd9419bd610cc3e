"""Issue 18: the defects a lecturer hit preparing one class, each with a test that would have caught it.

Real Chromium against a real server, as in test_dashboard.py (whose helpers these tests share). Screenshots
at 390, 768, 1024 and 1440 px go to artifacts/screenshots/.
"""

from __future__ import annotations

import csv
import io
import math

import pytest

from test_dashboard import PHASES, SIM_WAIT_MS, open_dashboard, page_state, traces, wait_rendered

pytestmark = pytest.mark.browser

POLIO = "preset=poliomyelitis&severity=50&steps=10"
MYELO = "preset=myelodysplasia&severity=50&steps=10"
WIDTHS = (390, 768, 1024, 1440)
#: Colours the cycle plots give the model's normal gait and the simulated gait (palette.js STYLE).
PLOT_SERIES_COLOURS = {"#0072b2", "#d55e00", "#e69f00"}


def set_number(page, selector: str, value: str) -> None:
    page.fill(selector, value)
    page.dispatch_event(selector, "change")


def wait_sweep_done(page) -> None:
    page.wait_for_function("document.getElementById('sweep').dataset.state === 'done' "
                           "&& document.getElementById('sweep-run').disabled === false", timeout=SIM_WAIT_MS)


# 1. stale results under an error ---------------------------------------------------------------------------

def test_an_input_out_of_range_marks_the_result_shown_as_previous(page, server):
    open_dashboard(page, server, POLIO)
    assert page.is_hidden("#stale-note") and "outdated" not in page.get_attribute("#plots", "class")
    page.click("#advanced summary")
    set_number(page, "#gait-step_length", "2")  # SL within [0.1, 1.6] m
    note = page.inner_text("#stale-note")
    assert page.is_visible("#stale-note") and note.startswith("Showing the previous result")
    assert "Poliomyelitis 50 %" in note and "out of range" in note
    for section in ("#plots", "#summary", "#stick"):
        assert "outdated" in page.get_attribute(section, "class"), section
    assert "Step length SL (m) must be between 0.1 and 1.6" in page.inner_text("#form-error")
    renders = int(page.get_attribute("body", "data-renders"))
    set_number(page, "#gait-step_length", "0.8")
    wait_rendered(page, renders + 1)
    assert page.is_hidden("#stale-note") and "outdated" not in page.get_attribute("#plots", "class")
    assert page.errors == [], page.errors


def test_a_server_error_says_what_in_words_and_marks_the_previous_result(page, server):
    """Polio 50 % with σ = −0.1: either the server cannot simulate it (an error in words, the old result
    marked as previous) or it answers a result for σ = −0.1 (then nothing is marked)."""
    open_dashboard(page, server, POLIO)
    renders = int(page.get_attribute("body", "data-renders"))
    page.click("#advanced summary")
    set_number(page, "#gait-knee_bias", "-0.1")
    page.wait_for_function("n => document.body.dataset.busy === 'false' && (Number(document.body.dataset.renders) "
                           "> n || document.getElementById('status').dataset.status === 'error')", arg=renders,
                           timeout=SIM_WAIT_MS)
    if page.get_attribute("#status", "data-status") == "error":
        detail = page.inner_text("#status-detail")
        assert page.inner_text("#status-headline") == "These inputs cannot be simulated"
        assert not detail.startswith(("knee_extension_peak", "pathology.", "gait.")), detail  # no field path
        note = page.inner_text("#stale-note")
        assert note.startswith("Showing the previous result") and "Poliomyelitis 50 %" in note
        assert "outdated" in page.get_attribute("#plots", "class")
        assert page.evaluate("window.pathogait.result.input.gait.knee_bias_rad") == pytest.approx(0.2)
    else:
        assert page.evaluate("window.pathogait.result.input.gait.knee_bias_rad") == pytest.approx(-0.1)
        assert page.is_hidden("#stale-note")
    # Chromium logs the 422 response itself; nothing else may reach the console
    errors = [e for e in page.errors if "responded with a status of 422" not in e]
    assert errors == [], errors


# 2 and 3. the sweep belongs to its inputs; GVS vs the model's normal gait and the effort change ---------------

def test_sweep_shows_the_deviation_from_normal_is_cleared_by_new_inputs_and_opens_its_own_points(page, server):
    open_dashboard(page, server, f"{POLIO}&sw_from=0&sw_to=60&sw_step=30")
    page.click("#sweep-run")
    wait_sweep_done(page)
    gvs = {t["meta"]: t for t in traces(page, "plot-sweep-gvs")}
    change = {t["meta"] for t in traces(page, "plot-sweep-change")}
    assert {"gvs-hip", "gvs-knee", "gvs-ankle"} <= set(gvs) and {"change-total", "change-knee"} <= change
    # at 0 % the weakness is absent: no deviation from the model's normal gait, no effort change
    x0 = page.evaluate("document.getElementById('plot-sweep-gvs').data.find(t => t.meta === 'gvs-knee').x")
    assert x0[0] == 0 and gvs["gvs-knee"]["y"][0] == pytest.approx(0, abs=1e-6)
    # the sweep's points are keyboard-operable: Tab to an Open button, press Enter
    renders = int(page.get_attribute("body", "data-renders"))
    button = page.locator("#sweep-table button[data-severity='30']")
    button.focus()
    page.keyboard.press("Enter")
    wait_rendered(page, renders + 1, timeout=120_000)
    result = page.evaluate("window.pathogait.result")
    assert (result["input"]["preset"], result["input"]["severity_pct"]) == ("poliomyelitis", 30)
    # the point drawn is the simulation opened: same GVS against the model's normal gait
    assert gvs["gvs-knee"]["y"][1] == pytest.approx(result["comparison"]["model_normal"]["joints"]["knee"]["gvs"])
    assert "sweep=1" in page.url
    # a new preset: the polio points must not stay (nor open myelodysplasia under polio's marks)
    page.select_option("#preset", "myelodysplasia")
    assert all(len(t["y"]) == 0 for t in traces(page, "plot-sweep-gps"))
    assert page.inner_text("#sweep-threshold") == "" and page.locator("#sweep-table button").count() == 0
    assert "cleared" in page.inner_text("#sweep-progress-text") and "sweep=1" not in page.url
    assert page.errors == [], page.errors


def test_the_threshold_is_bisected_on_the_server_and_every_walking_point_has_its_gvs(page, server):
    open_dashboard(page, server, "preset=myelodysplasia&severity=50&steps=10&sw_from=0&sw_to=111&sw_step=50")
    page.click("#sweep-run")
    wait_sweep_done(page)
    assert "bisected on the server" in page.inner_text("#sweep-threshold")
    assert page.locator("#sweep-table tbody tr").count() == 4  # 0, 50, 100, 111
    walking = page.evaluate("document.getElementById('plot-sweep-gvs').data.find(t => t.meta === 'gvs-knee').x")
    gps = page.evaluate("document.getElementById('plot-sweep-gps').data.find(t => t.meta === 'gps').x")
    assert sorted(walking) == sorted(gps) and len(gps) >= 3  # every walking point has its GVS too
    assert page.errors == [], page.errors


# 4. about the model -----------------------------------------------------------------------------------------

def test_about_the_model_gives_the_normal_gaits_own_numbers(page, server):
    open_dashboard(page, server, MYELO)
    page.click("#about summary")
    page.wait_for_selector("#about-numbers", timeout=SIM_WAIT_MS)
    normal = page.evaluate("""async () => (await (await fetch('/api/simulate', {method: 'POST',
        headers: {'Content-Type': 'application/json'},
        body: JSON.stringify({max_steps: 10, pathology: {preset: 'normal', side: 'right'}})})).json())""")
    text = page.inner_text("#about")
    assert f"Toe-off at {normal['phases']['model_toe_off_pct']:.0f} %" in text
    assert f"humans: {normal['phases']['human_toe_off_pct']:.0f} %" in text
    for joint in ("hip", "ankle"):
        r = normal["comparison"]["reference"]["joints"][joint]["correlation"]
        assert f"{joint}: shape correlation r = {r:.2f}" in text
    p = normal["comparison"]["percentile"]
    assert f"percentile {p['percentile']:.0f} among {p['n_normal']} normal adults" in text
    assert "Point feet" in text and "Single support" in text
    assert page.errors == [], page.errors


# 5. the Plotly mode bar --------------------------------------------------------------------------------------

def test_no_cloud_no_logo_and_one_png_path_with_title_and_legend(page, server):
    open_dashboard(page, server, MYELO)
    assert page.locator(".modebar, .modebar-btn, a.plotlyjsicon").count() == 0
    assert "Plotly Cloud" not in page.content() and "Share chart" not in page.content()
    page.evaluate("""() => { const real = window.Plotly.toImage; window.imagesMade = [];
        window.Plotly.toImage = (fig, opts) => { window.imagesMade.push(JSON.parse(JSON.stringify(
            {title: fig.layout.title, showlegend: fig.layout.showlegend, names: fig.data.map(t => t.name),
             labels: (fig.layout.annotations || []).map(a => a.text)})));
            return real(fig, opts); }; }""")
    card = page.locator(".plot-card", has=page.locator("#plot-angle-knee"))
    with page.expect_download() as info:
        card.locator("figcaption button").click()
    assert info.value.path().read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    made = page.evaluate("window.imagesMade")
    assert len(made) == 1 and made[0]["showlegend"] is True
    assert made[0]["title"]["text"].startswith("Knee flexion — Model, Myelodysplasia 50 %")
    assert "Model, normal gait" in made[0]["names"]
    assert made[0]["labels"] == [*PHASES, "TO human", "TO model", "TO patho"]  # the labels drawn over the plot
    assert page.errors == [], page.errors


# 6. keyboard --------------------------------------------------------------------------------------------------

def test_one_tab_pass_is_short_visible_and_in_reading_order(page, server):
    open_dashboard(page, server, MYELO)
    page.fill("#sweep-from", "40")  # three points: three Open buttons in the sweep's table
    page.fill("#sweep-to", "60")
    page.fill("#sweep-step", "10")
    page.dispatch_event("#sweep-step", "change")
    page.click("#sweep-run")
    wait_sweep_done(page)
    page.evaluate("document.activeElement.blur(); window.scrollTo(0, 0)")
    page.mouse.click(2, 2)  # the top-left corner of the top bar: Tab starts from the top of the page
    seen = []
    for _ in range(120):
        page.keyboard.press("Tab")
        info = page.evaluate("""() => { const e = document.activeElement;
            if (!e || e === document.body) return null;
            const r = e.getBoundingClientRect(), s = getComputedStyle(e);
            return {id: e.id || e.getAttribute('aria-label') || e.textContent.trim().slice(0, 30),
                    w: r.width, h: r.height, top: r.top, bottom: r.bottom, vh: innerHeight,
                    outline: s.outlineStyle, width: parseFloat(s.outlineWidth),
                    sweepPoint: !!e.closest('#sweep-table'), plotly: !!e.closest('.js-plotly-plot')}; }""")
        if info is None or (seen and info["id"] == seen[0]["id"]):
            break  # left the page, or came round again
        seen.append(info)
    ids = [s["id"] for s in seen]
    assert len(seen) <= 60, (len(seen), ids)
    assert not any(s["plotly"] for s in seen), ids
    for s in seen:  # focus is visible: a 2 px or wider outline on an element with a size, scrolled into view
        assert s["outline"] != "none" and s["width"] >= 2, s
        assert s["w"] > 0 and s["h"] > 0 and s["bottom"] > 0 and s["top"] < s["vh"], s
    assert sum(s["sweepPoint"] for s in seen) == 3, ids  # Open 40 %, 50 %, 60 %
    order = [ids.index(i) for i in ("preset", "severity", "side", "reference", "sweep-run")]
    assert order == sorted(order), ids
    assert page.errors == [], page.errors


def test_removing_a_custom_modifier_with_enter_keeps_the_focus(page, server):
    open_dashboard(page, server, MYELO)
    page.click("#advanced summary")
    page.click("#custom-add")
    page.click("#custom-add")
    page.focus(".custom-row:nth-child(1) button")
    page.keyboard.press("Enter")
    assert page.locator(".custom-row").count() == 1
    focused = page.evaluate("document.activeElement.getAttribute('aria-label') || document.activeElement.id")
    assert focused == "Remove modifier 1", focused
    page.keyboard.press("Enter")
    assert page.locator(".custom-row").count() == 0
    assert page.evaluate("document.activeElement.id") == "custom-add"


# 7. small screens ------------------------------------------------------------------------------------------

def boxes_overlap(a: dict, b: dict) -> bool:
    return a["x"] < b["x"] + b["w"] - 0.5 and b["x"] < a["x"] + a["w"] - 0.5 and \
        a["y"] < b["y"] + b["h"] - 0.5 and b["y"] < a["y"] + a["h"] - 0.5


def text_boxes(page, selector: str) -> list[dict]:
    return page.evaluate("""sel => [...document.querySelectorAll(sel)].map(e => {
        const r = e.getBoundingClientRect(); return {t: e.textContent, x: r.x, y: r.y, w: r.width, h: r.height}; })
        .filter(b => b.w > 0 && b.t.trim())""", selector)


@pytest.mark.parametrize("width", WIDTHS)
@pytest.mark.parametrize("projector", [False, True], ids=["normal", "projector"])
def test_layout_holds_at_each_width(page, server, screenshots, width, projector):
    page.set_viewport_size({"width": width, "height": 844 if width < 600 else 900})
    open_dashboard(page, server, MYELO + ("&big=1" if projector else ""))
    page.wait_for_timeout(300)
    assert page.evaluate("document.documentElement.scrollWidth") <= width, "the page is wider than the screen"
    widths = page.evaluate("[...document.querySelectorAll('.plot')].filter(p => p.offsetParent)"
                           ".map(p => p.getBoundingClientRect().width)")
    assert widths and min(widths) >= min(0.6 * width, 250), widths
    for pid in ("plot-angle-knee", "plot-moment-hip"):
        labels = text_boxes(page, f"#{pid} .plot-label")
        phases = [b for b in labels if b["t"] in ("IC", "LR", "MSt", "TSt", "PSw", "ISw", "MSw", "TSw")]
        assert len(phases) == 8, phases
        clash = [(a["t"], b["t"]) for i, a in enumerate(phases) for b in phases[i + 1:] if boxes_overlap(a, b)]
        assert clash == [], (pid, clash)
        ticks = text_boxes(page, f"#{pid} .xtick text, #{pid} .ytick text")
        box = page.locator(f"#{pid}").bounding_box()
        assert "100" in [t["t"] for t in ticks], (pid, ticks)  # the x axis' last label is drawn, and whole:
        cut = [t for t in ticks if t["x"] < box["x"] - 0.5 or t["x"] + t["w"] > box["x"] + box["width"] + 0.5]
        assert cut == [], (pid, cut)
    cells = text_boxes(page, "#plot-heatmap .heatmap-label text, #plot-heatmap text.heatmap-label")
    if width == 1440 and not projector:
        assert len(cells) == 24, cells  # 3 joints × 8 phases where there is room for them
    ticks = text_boxes(page, "#plot-heatmap .xtick text")
    for group in (cells, ticks):
        assert not any(boxes_overlap(a, b) for i, a in enumerate(group) for b in group[i + 1:]), group
    cut = page.evaluate("""() => [...document.querySelectorAll('.card')].filter(c => c.scrollWidth > c.clientWidth + 1)
        .map(c => ({id: c.id, hint: getComputedStyle(c, '::before').content}))""")
    assert all("Scroll sideways" in c["hint"] for c in cut), cut
    assert page.evaluate("document.querySelector('.tagline').getBoundingClientRect().height") < 80
    if width < 600 and not projector:
        slider = page.evaluate("document.getElementById('severity').getBoundingClientRect().bottom + scrollY")
        plot = page.evaluate("document.getElementById('plot-angle-hip').getBoundingClientRect().top + scrollY")
        assert plot - slider < 844, plot - slider  # one screen from the slider to the first plot
    suffix = "-projector" if projector else ""
    page.screenshot(path=screenshots / f"width-{width}{suffix}.png", full_page=True)
    assert page.errors == [], page.errors


# 8. custom modifiers -----------------------------------------------------------------------------------------

def test_custom_modifiers_start_neutral_and_every_invalid_field_is_named(page, server):
    open_dashboard(page, server, MYELO)
    before = page.evaluate("window.pathogait.result.status")
    renders = int(page.get_attribute("body", "data-renders"))
    page.click("#advanced summary")
    page.click("#custom-add")
    wait_rendered(page, renders + 1)
    row = page.locator(".custom-row").first
    assert row.locator("[data-field=kind]").input_value() == "strength"
    assert row.locator("[data-field=value]").input_value() == "1"
    result = page.evaluate("window.pathogait.result")
    assert result["status"] == before and result["input"]["custom"][0]["strength"] == 1
    # a torque cap starts at the normal gait's largest moment of that group: no change yet
    normal = result["cycle"]["normal"]["right"]["hip_moment_nm"]
    row.locator("[data-field=kind]").select_option("max_torque_nm")
    assert float(row.locator("[data-field=value]").input_value()) == math.ceil(max(0, *normal))
    wait_rendered(page, renders + 2)
    assert page.evaluate("window.pathogait.result.input.custom[0].max_torque_nm") == math.ceil(max(0, *normal))
    row.locator("[data-field=kind]").select_option("strength")
    assert row.locator("[data-field=value]").input_value() == "1"
    wait_rendered(page, renders + 3)
    set_number(page, ".custom-row [data-field=value]", "1.5")
    assert "Modifier 1 value must be between 0 and 1" in page.inner_text("#form-error")
    assert row.locator("[data-field=value]").get_attribute("aria-invalid") == "true"
    assert page.is_visible("#stale-note")
    assert page.errors == [], page.errors


# 9. the smaller ones -----------------------------------------------------------------------------------------

def test_stick_figure_colours_and_a_caption_true_to_the_model(page, server, screenshots):
    open_dashboard(page, server, "preset=normal&steps=10&phases=standard")
    colours = set()
    for value in ("10", "60"):
        page.evaluate("v => { const s = document.getElementById('stick-scrub'); s.value = v; "
                      "s.dispatchEvent(new Event('input', {bubbles: true})); }", value)
        colours |= {page.get_attribute(f"#stick-svg polyline.leg >> nth={i}", "stroke").lower() for i in (0, 1)}
    assert len(colours) == 2 and not colours & PLOT_SERIES_COLOURS, colours
    toe_off = page.evaluate("window.pathogait.result.cycle.legs.right.toe_off_pct")
    assert toe_off < 58
    page.evaluate("() => { const s = document.getElementById('stick-scrub'); s.value = '56'; "
                  "s.dispatchEvent(new Event('input', {bubbles: true})); }")
    caption = page.inner_text("#stick-caption")
    assert "PSw" in caption and "the model's right leg is in swing" in caption, caption
    assert f"toe-off: {round(toe_off)} %" in caption
    page.select_option("#phases", "model")
    page.evaluate("() => { const s = document.getElementById('stick-scrub'); s.value = '56'; "
                  "s.dispatchEvent(new Event('input', {bubbles: true})); }")
    assert "but the model" not in page.inner_text("#stick-caption")


def test_back_undoes_one_deliberate_change_at_a_time(page, server):
    open_dashboard(page, server, "preset=normal&steps=10")
    start = page.url
    renders = int(page.get_attribute("body", "data-renders"))
    page.select_option("#preset", "myelodysplasia")
    wait_rendered(page, renders + 1)
    page.evaluate("""() => { const s = document.getElementById('severity'); s.value = '50';
        s.dispatchEvent(new Event('input', {bubbles: true}));
        s.dispatchEvent(new Event('change', {bubbles: true})); }""")
    wait_rendered(page, renders + 2)
    assert page.evaluate("history.length") >= 3
    page.go_back()
    page.wait_for_function("document.getElementById('severity').value !== '50'")
    wait_rendered(page, renders + 3)
    assert page_state(page)["preset"] == "myelodysplasia" and page_state(page)["severity"] == 100
    assert page.evaluate("window.pathogait.result.input.severity_pct") == 100
    page.go_back()
    page.wait_for_function("document.getElementById('preset').value === 'normal'")
    assert page.url == start and page.input_value("#preset") == "normal"
    page.go_forward()
    page.wait_for_function("document.getElementById('preset').value === 'myelodysplasia'")
    assert page.errors == [], page.errors


def test_downloads_are_above_the_fold_and_the_csv_has_the_human_reference(page, server, downloads_dir):
    open_dashboard(page, server, "preset=normal&steps=10")
    for button in ("#download-csv", "#download-json"):
        box = page.locator(button).bounding_box()
        assert box["y"] + box["height"] <= 900, (button, box)
    assert page.inner_text("#severity-out") == "not used" and page.is_disabled("#severity")
    with page.expect_download() as info:
        page.click("#download-csv")
    rows = list(csv.DictReader(io.StringIO(info.value.path().read_text())))
    ref = page.evaluate("""async () => (await (await fetch('/api/simulate?detail=full', {method: 'POST',
        headers: {'Content-Type': 'application/json'}, body: JSON.stringify({max_steps: 10})})).json())
        .reference_curves""")  # the page's answer is lean; the full one carries the reference curves
    for key, quantity, joint in (("knee_flexion_deg", "angle", "knee"), ("ankle_moment_nm", "moment", "ankle")):
        assert float(rows[30][f"human_mean_{key}"]) == pytest.approx(ref[quantity][joint]["mean"][30])
        assert float(rows[30][f"human_sd_{key}"]) == pytest.approx(ref[quantity][joint]["sd"][30])
    assert page.errors == [], page.errors
