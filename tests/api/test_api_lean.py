"""POST /api/simulate's lean default body and gzip: what is dropped and shortened, and the size on the wire."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from pathogait.api.lean import DROPPED, EXACT, SIGNIFICANT_DIGITS, answer, lean_body, shortened_json

#: The normal gait with the default number of steps: the answer the dashboard asks for first.
NORMAL: dict = {}
#: The issue's goal for that answer with gzip (bytes on the wire).
WIRE_LIMIT_BYTES = 40_000


@pytest.fixture(scope="module")
def own_client(make_client):
    """An application of its own: the session's client must not hold the normal gait in its cache."""
    with make_client(cache_size=8) as c:
        yield c


@pytest.fixture(scope="module")
def answers(own_client):
    gzip = {"Accept-Encoding": "gzip"}
    lean = own_client.post("/api/simulate", json=NORMAL, headers=gzip)
    full = own_client.post("/api/simulate", params={"detail": "full"}, json=NORMAL, headers=gzip)
    assert lean.status_code == full.status_code == 200
    return lean, full


def _pairs(lean, full, path=""):
    """Every (path, lean value, full value) of the lean tree, with full's matching value."""
    if isinstance(full, dict):
        assert set(lean) == set(full), path
        for key in full:
            yield from _pairs(lean[key], full[key], f"{path}.{key}")
    elif isinstance(full, list):
        assert len(lean) == len(full), path
        for i, (a, b) in enumerate(zip(lean, full)):
            yield from _pairs(a, b, f"{path}[{i}]")
    else:
        yield path, lean, full


def test_lean_is_full_without_reference_curves_and_with_floats_shortened(answers):
    lean, full = (r.json() for r in answers)
    assert full["reference_curves"]["id"] == full["input"]["reference"] and full["status"].startswith("walking")
    assert all(key not in lean for key in DROPPED)
    assert all(lean[key] == full[key] for key in EXACT)
    floats = 0
    for path, a, b in _pairs({k: v for k, v in lean.items() if k not in EXACT},
                             {k: v for k, v in full.items() if k not in DROPPED + EXACT}):
        if isinstance(b, float):
            floats += 1
            assert a == float(f"{b:.{SIGNIFICANT_DIGITS}g}"), path
            assert math.isclose(a, b, rel_tol=0.5 * 10 ** (1 - SIGNIFICANT_DIGITS)), path
        else:
            assert a == b and type(a) is type(b), path
    assert floats > 1000  # the cycle, stick figure, comparisons: the bulk of the answer


def test_answers_are_gzipped_and_a_normal_gait_is_small_on_the_wire(answers):
    lean, full = answers
    for r in answers:
        assert r.headers["content-encoding"] == "gzip" and r.headers["x-pathogait-cache"] in ("hit", "miss")
    assert lean.num_bytes_downloaded <= WIRE_LIMIT_BYTES < len(full.content)
    assert full.num_bytes_downloaded < len(full.content)


def test_lean_and_full_bodies_are_each_byte_identical_for_identical_requests(own_client, answers):
    lean, full = answers
    again = own_client.post("/api/simulate", json={"max_steps": 40})
    again_full = own_client.post("/api/simulate?detail=full", json={"pathology": {"preset": "normal"}})
    assert again.headers["x-pathogait-cache"] == again_full.headers["x-pathogait-cache"] == "hit"
    assert again.content == lean.content and again_full.content == full.content
    assert json.loads(again_full.content)["reference_curves"]


def test_a_client_that_does_not_accept_gzip_gets_the_same_lean_body_plain(own_client, answers):
    plain = own_client.post("/api/simulate", json=NORMAL, headers={"Accept-Encoding": "identity"})
    assert plain.headers["x-pathogait-cache"] == "hit" and "content-encoding" not in plain.headers
    assert plain.num_bytes_downloaded == len(plain.content) and plain.content == answers[0].content


#: Floats of every magnitude, and those where rounding to 6 digits is hardest: about half way between two
#: 6-digit decimals, and next to a power of ten.
_floats = st.floats(allow_nan=False, allow_infinity=False)
_ulp = st.sampled_from([-np.inf, None, np.inf])  # one ulp down, none, one up


def _moved(x: float, towards) -> float:
    return x if towards is None else float(np.nextafter(x, towards))


_near_ties = st.builds(lambda k, e, towards: _moved((k + 0.5) * 10.0 ** e, towards),
                       st.integers(10 ** 5, 10 ** 6 - 1), st.integers(-20, 20), _ulp)
_near_powers = st.builds(lambda e, towards: _moved(10.0 ** e, towards), st.integers(-300, 300), _ulp)


_special = st.sampled_from([0.0, -0.0, 1e-4, 1e-5, 1e12, 1e13, 1e15, 1e16, 5e-324, 1.7976931348623157e308])


@settings(max_examples=300, deadline=None)
@given(st.lists(st.one_of(_floats, _near_ties, _near_powers, _special), max_size=40)
       .map(lambda xs: xs + [-x for x in xs]))
def test_vectorised_shortening_is_pythons_to_the_last_bit_and_written_as_json_writes_it(values):
    text, ends = shortened_json(np.array(values))
    assert len(ends) == len(values) and text.endswith(",") == bool(values) and (not values or ends[-1] == len(text))
    written = [text[begin:end - 1] for begin, end in zip([0, *ends[:-1]], ends)]
    expected = np.array([float(f"{v:.{SIGNIFICANT_DIGITS}g}") for v in values])
    assert np.array([float(w) for w in written]).view(np.int64).tolist() == expected.view(np.int64).tolist()
    assert written == [json.dumps(v) for v in expected.tolist()]


def _expected_lean(tree: dict) -> bytes:
    """The lean body written the plain way: every float shortened by Python, the tree written by json."""
    def short(value):
        if isinstance(value, float):
            return float(f"{value:.{SIGNIFICANT_DIGITS}g}")
        if isinstance(value, dict):
            return {k: short(v) for k, v in value.items()}
        return [short(v) for v in value] if isinstance(value, (list, tuple)) else value

    return json.dumps({k: v if k in EXACT else short(v) for k, v in tree.items() if k not in DROPPED},
                      allow_nan=False, separators=(",", ":")).encode()


_leaves = st.one_of(st.none(), st.booleans(), st.integers(-10 ** 20, 10 ** 20), st.text(max_size=5)
                    .filter(lambda t: "\0" not in t), _floats, _near_ties)
_trees = st.recursive(_leaves, lambda inner: st.one_of(
    st.lists(inner, max_size=5), st.lists(_floats, min_size=1, max_size=5), st.lists(inner, max_size=3).map(tuple),
    st.dictionaries(st.text(max_size=3).filter(lambda t: "\0" not in t), inner, max_size=4)), max_leaves=30)


@settings(max_examples=300, deadline=None)
@given(st.dictionaries(st.sampled_from(["a", "steps", *EXACT, *DROPPED]), _trees, max_size=4))
def test_lean_body_is_the_tree_with_floats_shortened_written_by_json(tree):
    assert lean_body(tree) == _expected_lean(tree)


def test_a_lean_body_refuses_what_json_refuses():
    with pytest.raises(ValueError):
        lean_body({"x": [1.0, float("nan")]})
    with pytest.raises(ValueError):
        lean_body({"x": {"y": float("inf")}})


def test_a_small_answer_is_not_compressed(client):
    r = client.get("/api/health", headers={"Accept-Encoding": "gzip"})
    assert r.status_code == 200 and "content-encoding" not in r.headers


def test_detail_accepts_only_lean_or_full(client):
    r = client.post("/api/simulate?detail=everything", json=NORMAL)
    assert r.status_code == 422 and r.json()["errors"][0]["field"] == "detail"


def test_a_lean_body_always_belongs_to_the_full_body_it_answers(make_client, monkeypatch):
    """The same request answered twice differently (the result cache kept nothing): each lean body is its own."""
    with make_client(cache_size=8) as c:
        monkeypatch.setattr(c.app.state.cache, "size", 0)
        bodies = iter([{"status": "fell", "message": "first", "x": 0.1234567891},
                       {"status": "fell", "message": "second", "x": 2.0}])

        async def fake_run(func, request, data_dir):
            return answer({**next(bodies), "input": request.canonical()})

        monkeypatch.setattr(c.app.state.pool, "run", fake_run)
        first, second = (c.post("/api/simulate", json={"max_steps": 2}).json() for _ in range(2))
        assert (first["message"], first["x"]) == ("first", 0.123457)
        assert (second["message"], second["x"]) == ("second", 2.0)
