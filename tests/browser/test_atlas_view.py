"""The Atlas view in a real browser against a real server: run with progress, the heat map and its boundary,
hover numbers, a measure switch, a click opening the cell in the main view, the URL state."""

from __future__ import annotations

import pytest

from test_dashboard import SIM_WAIT_MS, open_dashboard, page_state, wait_rendered

pytestmark = pytest.mark.browser

#: Poliomyelitis, 3 × 2 cells of few steps: walks at 0 and 50 %, fails at 100 % (README), so a boundary.
QUERY = "preset=poliomyelitis&severity=50&steps=4&at_x=severity:0:119:3&at_y=speed:1.2:1.6:2&at_m=walking"


def atlas_traces(page) -> dict:
    return page.evaluate("""() => Object.fromEntries(document.getElementById('plot-atlas').data.map(t => [t.meta, {
        x: Array.from(t.x || []), y: Array.from(t.y || []), z: t.z ? t.z.map(r => Array.from(r)) : null,
        text: t.text ? t.text.map(r => Array.from(r)) : null}]))""")


def test_an_atlas_runs_draws_its_boundary_and_opens_a_cell(page, server, screenshots):
    open_dashboard(page, server, QUERY)
    assert page.input_value("#atlas-x-name") == "severity" and page.input_value("#atlas-y-hi") == "1.6"
    assert page.input_value("#atlas-measure") == "walking"
    page.click("#atlas-run")
    page.wait_for_function("document.getElementById('atlas').dataset.state === 'done'", timeout=SIM_WAIT_MS)
    assert "6 of 6 cells" in page.inner_text("#atlas-progress-text") and "atlas=1" in page.url
    t = atlas_traces(page)
    assert t["measure"]["x"] == [0, 59.5, 119] and t["measure"]["y"] == [1.2, 1.6]
    assert [row[0] for row in t["measure"]["z"]] == [1, 1] and [row[2] for row in t["measure"]["z"]] == [0, 0]
    assert "walking" in t["measure"]["text"][0][0] and "steps" in t["measure"]["text"][0][0]
    assert set(v for v in t["boundary"]["x"] if v is not None) == {89.25}  # between 59.5 % and 119 %
    assert t["fails"]["z"][0] == [None, None, 1]
    page.locator("#atlas").screenshot(path=screenshots / "atlas.png")
    page.select_option("#atlas-measure", "sagittal_gps_deg")
    gps = atlas_traces(page)["measure"]["z"]
    assert gps[0][2] is None and 5 < gps[0][0] < 40 and "at_m=sagittal_gps_deg" in page.url
    # a click on the (0 %, 1.6 m/s) cell opens it in the main view (a cache hit)
    renders = int(page.get_attribute("body", "data-renders"))
    page.locator("#plot-atlas").scroll_into_view_if_needed()
    x, y = page.evaluate("""() => {
        const gd = document.getElementById('plot-atlas'), xa = gd._fullLayout.xaxis, ya = gd._fullLayout.yaxis;
        const box = gd.getBoundingClientRect();
        return [box.left + xa._offset + xa.l2p(0), box.top + ya._offset + ya.l2p(1.6)];
    }""")
    page.mouse.move(x, y)
    page.mouse.click(x, y)
    wait_rendered(page, renders + 1, timeout=120_000)
    state = page_state(page)
    assert state["severity"] == 0 and state["gait"]["speed"] == 1.6 and "vp=1.6" in page.url
    assert page.errors == [], page.errors


def test_invalid_atlas_inputs_are_flagged_and_not_sent(page, server):
    open_dashboard(page, server, "preset=poliomyelitis&steps=4&at_x=severity:0:100:3&at_y=severity:0:50:2")
    page.click("#atlas-run")
    assert "different parameters" in page.inner_text("#atlas-error")
    page.select_option("#atlas-y-name", "k")
    page.fill("#atlas-y-hi", "1500")
    page.dispatch_event("#atlas-y-hi", "change")
    page.click("#atlas-run")
    assert "k must lie in [0.1, 1000]" in page.inner_text("#atlas-error")
    assert page.get_attribute("#atlas", "data-state") == "idle"
    assert page.errors == [], page.errors


def test_a_gain_cell_opens_with_its_gain_and_the_atlas_carries_the_model(page, server):
    open_dashboard(page, server, "preset=poliomyelitis&steps=4&contact=unilateral")
    out = page.evaluate("""async () => {
        const { atlasBody, stateAtCell } = await import('/js/atlas-state.js');
        const { simulateBody } = await import('/js/state.js');
        const state = window.pathogait.state;
        const cell = stateAtCell(state, { lam: 25, k: 40 });
        const body = atlasBody(simulateBody(state), { x: { name: 'lam', lo: 5, hi: 50, n: 3 },
                                                      y: { name: 'k', lo: 5, hi: 50, n: 3 } });
        return { model: cell.model, body, unknown: stateAtCell(state, { height: 1 }) };
    }""")
    assert out["model"] == {"contact": "unilateral", "lam": [25, 25, 25, 25], "k": 40}
    assert out["body"]["model"] == {"contact": "unilateral"} and out["unknown"] is None
    # the server takes that body as it is
    r = page.request.post(f"{server}/api/atlas", data=out["body"])
    assert r.status in (200, 202), r.text()
    job = r.json()
    page.request.delete(f"{server}/api/atlas/{job['id']}")
    assert page.errors == [], page.errors


def test_back_keeps_the_atlas_inputs_and_the_pins(page, server):
    # Back undoes a control change; the atlas inputs and the pinned scenarios are not history steps: both stay
    # on the page and in its URL (they were lost from the state and the URL before)
    open_dashboard(page, server, QUERY)
    page.click("#pin")
    page.wait_for_function("location.search.includes('pin=')")
    atlas_before = page_state(page)["atlas"]
    renders = int(page.get_attribute("body", "data-renders"))
    page.select_option("#preset", "myelodysplasia")
    wait_rendered(page, renders + 1, timeout=120_000)
    page.go_back()
    page.wait_for_function("document.getElementById('preset').value === 'poliomyelitis'")
    page.wait_for_function("location.search.includes('at_x=')")
    state = page_state(page)
    assert state["preset"] == "poliomyelitis" and state["atlas"] == atlas_before
    assert "at_x=severity" in page.url and "at_y=speed" in page.url and "at_m=walking" in page.url
    assert "pin=" in page.url and page.input_value("#atlas-y-hi") == "1.6"
    assert page.errors == [], page.errors
