"""Issue 13, the dashboard's part: a failed walk shows what was simulated, the ground reaction is plotted on
request, a pinned walk that violated unilateral contact says so in words, the model options live in Advanced
and in the URL with the server's own ranges, and the page degrades when the server has none of them.

Where the server does not yet answer the contract's `contact` block or `model` schema (another branch builds
them), the tests add exactly that contract to the real answer in the browser, so the page is held to it.
"""

from __future__ import annotations

import json

import pytest

from test_dashboard import FALLING, SIM_WAIT_MS, annotations, open_dashboard, traces

pytestmark = pytest.mark.browser

MYELO = "preset=myelodysplasia&severity=50&steps=10"
#: The model part of the request schema as issue 13 specifies it (used only if the server lacks it).
MODEL_SCHEMA = {
    "ModelIn": {"type": "object", "properties": {
        "contact": {"type": "string", "enum": ["pinned", "unilateral"], "default": "pinned", "title": "Contact",
                    "description": "pinned stance foot (the paper) or unilateral contact"},
        "controller": {"$ref": "#/components/schemas/ControllerIn"}}},
    "ControllerIn": {"type": "object", "properties": {
        "law": {"type": "string", "enum": ["slotine_li", "computed_torque"], "default": "slotine_li", "title": "Law"},
        "alpha": {"type": "array", "items": {"type": "number", "minimum": 0.5, "maximum": 100}, "minItems": 5,
                  "maxItems": 5, "default": [10, 10, 10, 10, 10], "title": "α (1/s)"},
        "lam": {"type": "array", "items": {"type": "number", "minimum": 0.5, "maximum": 100}, "minItems": 4,
                "maxItems": 4, "default": [30, 30, 30, 30], "title": "Λ (1/s)"},
        "k": {"type": "number", "minimum": 0, "maximum": 500, "default": 20, "title": "K (rad/s²)"},
        "boundary": {"type": "number", "exclusiveMinimum": 0, "maximum": 10, "default": 0.1, "title": "Φ (rad/s)"},
        "kd": {"type": "number", "minimum": 0, "maximum": 200, "default": 20, "title": "kd (1/s)"}}},
}


def contact_block(result: dict) -> dict:
    """The contract's contact block for a pinned walk, from the result's own ground reaction."""
    g = result["ground_reaction"]
    negative = [i for i, f in enumerate(g["normal_n"]) if f < 0]
    return {"model": "pinned", "violated": bool(negative), "min_normal_force_n": min(g["normal_n"]),
            "negative_normal_share_pct": 100 * len(negative) / len(g["normal_n"]),
            "first_violation": {"step": g["step"][negative[0]], "time_s": g["time_s"][negative[0]]} if negative
            else None, "max_friction_ratio": 0.4, "friction_above_1_share_pct": 0.0}


def test_a_failed_walk_shows_what_was_simulated_up_to_the_failure(page, server, screenshots):
    open_dashboard(page, server, FALLING)
    result = page.evaluate("window.pathogait.result")
    assert result["cycle"] is None and result["status"] in ("fell", "failed")
    end = result["failure"]["time_s"]
    for pid in ("plot-angle-knee", "plot-moment-hip"):
        data = page.evaluate("id => document.getElementById(id).data.map(t => ({meta: t.meta, x: Array.from(t.x)}))",
                             pid)
        assert [t["meta"] for t in data] == ["timeline"]
        assert data[0]["x"][0] == 0 and data[0]["x"][-1] == pytest.approx(end, abs=0.006)
        assert "failure" in [a["name"] for a in annotations(page, pid)]
        layout_x = page.evaluate("id => document.getElementById(id).layout.xaxis.title.text", pid)
        assert layout_x.startswith("time")
    assert "up to the failure" in page.inner_text("#title-angle-knee")
    # the stick figure plays the walk up to the fall and marks the moment of failure at its end
    assert page.is_enabled("#stick-play")
    page.focus("#stick-scrub")
    page.keyboard.press("End")
    caption = page.inner_text("#stick-caption")
    assert "the moment of failure" in caption and f"t = {end:.2f} s" in caption, caption
    assert page.get_attribute("#stick-svg .failure-mark", "visibility") == "visible"
    page.keyboard.press("Home")
    assert page.inner_text("#stick-caption").startswith("t = 0.00 s")
    assert page.get_attribute("#stick-svg .failure-mark", "visibility") == "hidden"
    page.screenshot(path=screenshots / "failure-timeline.png", full_page=True)
    assert page.errors == [], page.errors


def test_a_walk_that_fails_after_a_cycle_shows_that_cycle_or_the_whole_walk(page, server):
    """Myelodysplasia at 125 % falls at step 4 (under the default assumptions): its last complete cycle first,
    the walk up to the fall on request."""
    open_dashboard(page, server, "preset=myelodysplasia&severity=125&steps=10")
    result = page.evaluate("window.pathogait.result")
    assert result["status"] in ("fell", "failed") and result["cycle"] is not None, result["status"]
    assert "pathological" in [t["meta"] for t in traces(page, "plot-angle-knee")]
    assert page.is_visible("#timeline-option")
    page.check("#show-timeline")
    page.wait_for_function("document.getElementById('plot-angle-knee').data[0].meta === 'timeline'")
    assert "tl=1" in page.url
    steps = [a["text"] for a in annotations(page, "plot-angle-knee") if a["name"] == "step-label"]
    assert steps[0] == "step 1" and steps[-1] == f"step {result['failure']['step']}", steps
    page.focus("#stick-scrub")
    page.keyboard.press("End")
    assert "the moment of failure" in page.inner_text("#stick-caption")
    page.uncheck("#show-timeline")
    page.wait_for_function("document.getElementById('plot-angle-knee').data.some(t => t.meta === 'pathological')")
    assert page.errors == [], page.errors


def test_the_normal_reaction_is_plotted_on_request(page, server):
    open_dashboard(page, server, MYELO)
    assert page.is_hidden("#grf-card")
    page.check("#show-grf")
    assert page.is_visible("#grf-card") and "grf=1" in page.url
    page.wait_for_function("document.getElementById('plot-grf').data?.length > 0")
    grf = {t["meta"]: t for t in traces(page, "plot-grf")}
    expected = page.evaluate("window.pathogait.result.ground_reaction.normal_n")
    assert grf["normal-force"]["y"] == pytest.approx(expected)
    assert min(grf["pull"]["y"]) == pytest.approx(min(0, min(expected)))
    page.uncheck("#show-grf")
    assert page.is_hidden("#grf-card") and "grf=1" not in page.url
    assert page.errors == [], page.errors


def test_a_pinned_walk_the_ground_held_down_says_so_in_words(page, server):
    """The real answer, with the contract's contact block as a pinned walk that violated it if the server
    sends none: the sentence carries the block's numbers."""
    def add_violation(route):
        response = route.fetch()
        body = response.json()
        if "contact" not in body and body.get("ground_reaction"):
            block = contact_block(body)
            body["contact"] = {**block, "violated": True, "min_normal_force_n": -262.0,
                               "negative_normal_share_pct": 12.0, "first_violation": {"step": 3, "time_s": 1.71}}
        route.fulfill(response=response, body=json.dumps(body), headers={**response.headers})

    page.route("**/api/simulate", add_violation)
    open_dashboard(page, server, MYELO)
    contact = page.evaluate("window.pathogait.result.contact")
    text = page.inner_text("#status")
    if contact["violated"] and contact["model"] == "pinned":
        assert (f"the ground would have had to pull the foot down with up to "
                f"{abs(contact['min_normal_force_n']):.0f} N during {contact['negative_normal_share_pct']:.0f} % "
                f"of stance") in text, text
        assert page.is_visible("#contact-note")
    assert page.errors == [], page.errors


def test_without_a_contact_block_the_page_says_nothing_about_contact(page, server):
    def drop_contact(route):
        response = route.fetch()
        body = response.json()
        body.pop("contact", None)
        route.fulfill(response=response, body=json.dumps(body), headers={**response.headers})

    page.route("**/api/simulate", drop_contact)
    open_dashboard(page, server, MYELO)
    assert page.locator("#contact-note").count() == 0
    assert page.get_attribute("#status", "data-status").startswith("walking")
    assert page.errors == [], page.errors


def test_model_options_follow_the_servers_schema_and_the_url(page, server):
    real = json.loads(page.request.get(f"{server}/openapi.json").text())
    has_model = "model" in real["components"]["schemas"]["SimulateIn"]["properties"]
    if not has_model:  # the contract of issue 13, added to the real schema
        def add_model(route):
            response = route.fetch()
            body = response.json()
            body["components"]["schemas"].update(MODEL_SCHEMA)
            body["components"]["schemas"]["SimulateIn"]["properties"]["model"] = {
                "anyOf": [{"$ref": "#/components/schemas/ModelIn"}, {"type": "null"}]}
            route.fulfill(response=response, body=json.dumps(body), headers={**response.headers})
        page.route("**/openapi.json", add_model)
    bodies = []
    page.on("request", lambda r: bodies.append(r.post_data_json) if r.url.endswith("/api/simulate") else None)
    open_dashboard(page, server, MYELO)
    page.click("#advanced summary")
    schema = real if has_model else {"components": {"schemas": MODEL_SCHEMA}}
    controller = schema["components"]["schemas"]["ControllerIn"]["properties"]
    lam = controller["lam"]
    assert page.locator("#model-lam input").count() == lam["maxItems"]
    first = page.locator("#model-lam-0")
    assert float(first.get_attribute("max")) == lam["items"]["maximum"]
    assert float(first.input_value()) == lam["default"][0]
    assert all("model" not in (b or {}) for b in bodies)  # defaults are not sent
    renders = int(page.get_attribute("body", "data-renders"))
    page.fill("#model-lam-0", "25")
    page.dispatch_event("#model-lam-0", "change")
    assert "lam=25%2C" in page.url or "lam=25," in page.url
    page.wait_for_function("n => document.body.dataset.busy === 'false' && (Number(document.body.dataset.renders) "
                           "> n || document.getElementById('status').dataset.status === 'error')", arg=renders,
                           timeout=SIM_WAIT_MS)
    sent = bodies[-1]["model"]["controller"]["lam"]
    assert sent == [25] + lam["default"][1:]
    # out of the schema's range: named, not sent
    count = len(bodies)
    page.fill("#model-lam-0", str(lam["items"]["maximum"] * 2))
    page.dispatch_event("#model-lam-0", "change")
    assert "must be between" in page.inner_text("#form-error") and len(bodies) == count
    # the URL restores it
    page.fill("#model-lam-0", "25")
    page.dispatch_event("#model-lam-0", "change")
    url = page.url
    fresh = page.context.new_page()
    try:
        if not has_model:
            fresh.route("**/openapi.json", add_model)
        fresh.goto(url)
        fresh.wait_for_function("document.getElementById('model-lam-0')")
        assert fresh.input_value("#model-lam-0") == "25"
        assert fresh.get_attribute("#advanced", "open") is not None
    finally:
        fresh.close()


def test_a_server_without_model_options_gets_none(page, server):
    def strip_model(route):
        response = route.fetch()
        body = response.json()
        body["components"]["schemas"]["SimulateIn"]["properties"].pop("model", None)
        route.fulfill(response=response, body=json.dumps(body), headers={**response.headers})

    page.route("**/openapi.json", strip_model)
    bodies = []
    page.on("request", lambda r: bodies.append(r.post_data_json) if r.url.endswith("/api/simulate") else None)
    open_dashboard(page, server, f"{MYELO}&lam=25,25,25,25&contact=unilateral")
    page.click("#advanced summary")
    assert page.is_visible("#model-absent")
    assert bodies and all("model" not in b for b in bodies)
    assert "lam=" not in page.url and "contact=" not in page.url
    assert page.errors == [], page.errors
