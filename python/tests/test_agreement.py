"""Every op of the module agrees with `rbhd query` on the same request: the same answer object, or the
same error code and message. Exact in rational over random chapter states (chapter_states.py), and in
double and mp50 on requests that take the floating paths."""
import pytest
from hypothesis import given, strategies as st

import rbhd
from chapter_states import inputs, states, touching
from conftest import CHAPTER, Query, answer, expected


@pytest.mark.parametrize("scalar", ["double", "mp50", "mp100", "rational"])
@pytest.mark.parametrize("op", ["check", "modes", "transitions", "achievable"])
def test_whole_model_ops(chapter, query, op, scalar):
    r = {"op": op, "scalar": scalar}
    if op == "achievable":
        r["u"] = [0, -10]
    assert answer(chapter, r) == expected(query, r)


@given(states(), states(), inputs, st.sampled_from([None, 0, 2]), st.data())
def test_state_ops_exact_over_random_chapter_states(chapter, query, state, other, u, order, data):
    """domain, flow, reset and guard at a random state of D_I, and at a mixed (usually invalid) one."""
    mode, q, qd = state
    T = touching(q)
    J = data.draw(st.sampled_from([[]] + [[k] for k in T] + ([T] if len(T) == 2 else [])), label="to")
    requests = [
        {"op": "domain", "mode": mode, "q": q, "qd": qd},
        {"op": "flow", "mode": mode, "q": q, "qd": qd, "u": u},
        {"op": "guard", "mode": mode, "q": q, "qd": qd, "u": u},
        {"op": "reset", "from": mode, "to": J, "q": q, "qd": qd},
        {"op": "domain", "mode": other[0], "q": q, "qd": other[2]},
        {"op": "guard", "mode": other[0], "q": q, "qd": other[2], "t": 1},
    ]
    for r in requests:
        r["scalar"] = "rational"
        if order is not None and r["op"] == "guard":
            r["max_trend_order"] = order
        assert answer(chapter, r) == expected(query, r), r


@given(states(), inputs, st.sampled_from(["double", "mp50"]))
def test_state_ops_in_floating_scalars(chapter, query, state, u, scalar):
    mode, q, qd = state
    q, qd = [float(x) for x in q], [float(x) for x in qd]
    for op in ("domain", "flow", "guard"):
        r = {"op": op, "mode": mode, "q": q, "qd": qd, "u": [float(x) for x in u], "scalar": scalar}
        assert answer(chapter, r) == expected(query, r), r


@pytest.mark.parametrize("scalar", ["double", "mp50"])
def test_simulate_with_trajectory(chapter, query, scalar):
    r = {"op": "simulate", "mode": [], "q": [0, 0], "qd": [1, 0], "u": [0, -10], "until": 3, "trajectory": True,
         "scalar": scalar}
    a, e = answer(chapter, r), expected(query, r)
    columns = a.pop("trajectory")
    points = e.pop("trajectory")
    assert a == e
    assert [{"gaps": g, "j": j, "lambda": lam, "mode": m, "q": q, "qd": qd, "t": t}
            for t, j, q, qd, g, m, lam in zip(columns["t"], columns["j"], columns["q"], columns["qd"],
                                               columns["gaps"], columns["mode"], columns["lambda"])] == points


@pytest.mark.parametrize("request_", [
    {"op": "flow", "mode": ["1"], "q": [0, 0], "qd": [0, 0]},                # state_not_in_domain
    {"op": "guard", "mode": ["5"], "q": [0, 0], "qd": [0, 0]},               # unknown_constraint
    {"op": "guard", "mode": ["1", "3"], "q": [0, 1], "qd": [0, 0]},          # not_a_mode
    {"op": "domain", "mode": [], "q": [0, 0, 0], "qd": [0, 0]},              # dimension_mismatch
    {"op": "domain", "mode": [], "q": ["1/0", 0], "qd": [0, 0], "scalar": "rational"},  # not_a_number
    {"op": "domain", "mode": [], "q": ["x", 0], "qd": [0, 0]},               # not_a_number
    {"op": "modes", "scalar": "quad"},                                       # usage
    {"op": "guard", "mode": [], "q": [0, 0], "qd": [0, 0], "max_trend_order": 65},  # usage
    {"op": "simulate", "mode": [], "q": [0, 0], "qd": [1, 0], "until": 1, "scalar": "rational"},  # not_supported
    {"op": "simulate", "mode": [], "q": [0, 0], "qd": [1, 0]},               # dimension_mismatch (until)
    {"op": "simulate", "mode": [], "q": [0, 0], "qd": [1, 0], "until": 1, "tol": -1},  # usage
    {"op": "simulate", "mode": [], "q": [0, 0], "qd": [1, 0], "until": 1, "zeno": "go"},  # usage
    {"op": "guard", "mode": "1", "q": [0, 0], "qd": [0, 0]},                 # not_a_mode
    {"op": "simulate", "mode": [], "q": [0, 0], "qd": [1, 0], "until": 1, "samples": "many"},  # parse_error
])
def test_errors_are_the_same_code_and_message(chapter, query, request_):
    a = answer(chapter, request_)
    assert "error" in a, a
    assert a == expected(query, request_)


def test_parameters_as_on_the_command_line():
    m, q = rbhd.Model(CHAPTER, params={"m": "2"}), Query(CHAPTER, [("m", "2")])
    try:
        r = {"op": "flow", "mode": [], "q": [0, 0], "qd": [0, 0], "u": [1, "1/3"], "scalar": "rational"}
        assert answer(m, r) == expected(q, r)
        assert answer(m, r)["qdd"] == ["1/2", "1/6"]
    finally:
        q.close()
