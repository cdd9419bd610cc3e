"""The page's inputs are the API's: every range, step, default, option, limit and phase label in Chromium is the
one GET /api/meta states (the page holds no copy of them)."""

from __future__ import annotations

import json
import math
import urllib.request

import pytest

from test_dashboard import annotations, page_state, wait_rendered

pytestmark = pytest.mark.browser


@pytest.fixture(scope="module")
def meta(server):
    with urllib.request.urlopen(f"{server}/api/meta", timeout=10) as response:
        return json.load(response)


def attrs(page, selector: str) -> dict:
    return page.evaluate("""s => { const e = document.querySelector(s); const a = n => e.getAttribute(n);
        return {min: a('min'), max: a('max'), step: a('step'), value: e.value}; }""", selector)


def number(text):
    return None if text is None else float(text)


def options(page, selector: str) -> list[list[str]]:
    return page.evaluate("s => [...document.querySelectorAll(s + ' option')].map(o => [o.value, o.textContent])",
                         selector)


def assert_bounds(page, selector: str, field: dict) -> None:
    got = attrs(page, selector)
    assert (number(got["min"]), number(got["max"]), number(got["step"])) == (field["min"], field["max"],
                                                                             field["step"]), selector


def test_default_page_inputs_are_the_api_defaults_and_ranges(page, server, meta):
    page.goto(f"{server}/")
    wait_rendered(page)
    for field in meta["gait"]:
        selector = f"#gait-{field['name']}"
        assert_bounds(page, selector, field)
        assert math.isclose(float(attrs(page, selector)["value"]), field["default"]), selector
        label = page.text_content(f"label[for=gait-{field['name']}]")
        assert field["label"] in label and field["unit"] in label
    assert_bounds(page, "#max-steps", meta["max_steps"])
    assert int(attrs(page, "#max-steps")["value"]) == meta["max_steps"]["default"]
    assert page.text_content("label[for=max-steps]") == meta["max_steps"]["label"]
    severity = attrs(page, "#severity")
    assert number(severity["min"]) == meta["severity"]["min"] and number(severity["step"]) == meta["severity"]["step"]
    assert float(severity["value"]) == meta["severity"]["default"]
    state = page_state(page)
    assert state["preset"] == meta["default_preset"] and state["side"] == meta["default_side"]
    assert state["reference"] == meta["default_reference"] and state["hip"] == meta["default_hip"]
    assert state["maxSteps"] == meta["max_steps"]["default"] and state["severity"] == meta["severity"]["default"]
    assert state["gait"]["step_length_reading"] == meta["default_step_length_reading"]
    assert {k: v for k, v in state["gait"].items() if k != "step_length_reading"} == {
        f["name"]: f["default"] for f in meta["gait"]}
    for selector, choices in (("#side", meta["sides"]), ("#hip", meta["hip_options"]),
                              ("#reading", meta["step_length_readings"])):
        assert options(page, selector) == [[c["value"], c["label"]] for c in choices], selector
    assert f"toe-off {meta['human_toe_off_pct']:g} %" in dict(options(page, "#phases"))["standard"]
    # the Rancho phases drawn (human timing) are the API's, labelled and named
    drawn = [a for a in annotations(page, "plot-angle-knee") if a["name"] == "phase-label"]
    assert [a["text"] for a in drawn] == [p["name"] for p in meta["phases"]]
    hover = page.evaluate("""() => [...document.querySelectorAll('#plot-angle-knee .plot-label')]
        .filter(e => e.dataset.name === 'phase-label').map(e => e.title)""")
    assert hover == [p["long_name"] for p in meta["phases"]]
    assert page.errors == [], page.errors


def test_custom_modifier_limits_are_the_api_limits(page, server, meta):
    page.goto(f"{server}/?steps=2")
    page.wait_for_function("window.pathogait.booted")
    page.click("#advanced summary")
    page.click("#custom-add")
    row = page.locator(".custom-row").first
    kinds = {k["name"]: k for k in meta["modifier_kinds"]}
    first = meta["modifier_kinds"][0]
    assert_bounds(page, ".custom-row [data-field=value]", first)
    assert row.locator("[data-field=kind]").input_value() == first["name"]
    assert [v for v, _ in options(page, ".custom-row [data-field=joint]")] == meta["joints"]
    assert [v for v, _ in options(page, ".custom-row [data-field=action]")] == meta["actions"]
    assert [v for v, _ in options(page, ".custom-row [data-field=side]")] == [s["value"] for s in meta["sides"]]
    assert [v for v, _ in options(page, ".custom-row [data-field=kind]")] == list(kinds)
    for name, kind in kinds.items():
        row.locator("[data-field=kind]").select_option(name)
        assert_bounds(page, ".custom-row [data-field=value]", kind)
    for _ in range(meta["max_custom"] + 2):
        if page.is_disabled("#custom-add"):
            break
        page.click("#custom-add")
    assert page.locator(".custom-row").count() == meta["max_custom"] and page.is_disabled("#custom-add")
    assert page.errors == [], page.errors


def test_the_url_is_read_within_the_api_ranges(page, server, meta):
    lo, hi = meta["max_steps"]["min"], meta["max_steps"]["max"]
    page.goto(f"{server}/?steps={lo}")
    page.wait_for_function("window.pathogait.booted")
    assert page_state(page)["maxSteps"] == lo and attrs(page, "#max-steps")["value"] == str(lo)
    page.goto(f"{server}/?steps={hi + 1}&severity={meta['severity']['max'] + 1}")
    page.wait_for_function("window.pathogait.booted")
    state = page_state(page)
    assert state["maxSteps"] == meta["max_steps"]["default"] and state["severity"] == meta["severity"]["default"]
    assert page.errors == [], page.errors
