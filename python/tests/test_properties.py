"""Properties a simulator tester would write, one per component, over random chapter states
(chapter_states.py), exact in rational except for simulate."""
from fractions import Fraction

import pytest
from hypothesis import assume, given, strategies as st

import rbhd
from chapter_states import GRADIENT, gap_scales, gaps, inputs, states, touching
from conftest import CHAPTER

EPS = 2.0**-52


@pytest.fixture(scope="module", params=["1", "3"])
def model(request):
    """The chapter with mass m = 1 and m = 3 (energies scale with m, so both must hold)."""
    return rbhd.Model(CHAPTER, params={"m": request.param}), Fraction(request.param)


def kinetic(m, qd):
    return Fraction(m) / 2 * (qd[0] ** 2 + qd[1] ** 2)  # M = m·I


@given(states(), st.data())
def test_reset_lands_on_the_new_mode_and_never_gains_energy(model, state, data):
    """R_I,J (9): A_J qd⁺ = 0 (and (q, qd⁺) ∈ D_J), q unchanged, and T(qd⁺) ≤ T(qd⁻): a plastic impact
    is the M-orthogonal projection onto ker A_J, so it dissipates."""
    model, m = model
    mode, q, qd = state
    T = touching(q)
    J = data.draw(st.sampled_from([[k] for k in T] + ([T] if len(T) == 2 else [])) if T else st.just([]), label="to")
    r = model.reset(mode, J, q, qd, scalar="rational")
    qd_plus = r["qd"]
    assert r["q"] == q
    for k in J:
        a, b = GRADIENT[k]
        assert a * qd_plus[0] + b * qd_plus[1] == 0
    assert model.domain(J, q, qd_plus, scalar="rational")["in_domain"]
    assert kinetic(m, qd_plus) <= kinetic(m, qd)


@given(states(), inputs)
def test_frictionless_guard_has_exactly_one_admissible_element(model, state, u):
    """The chapter is frictionless: the guard's admissible set (5)-(8) is a single mode, `stays` says
    whether it is the mode itself and `next` lists it otherwise."""
    model, _ = model
    mode, q, qd = state
    g = model.guard(mode, q, qd, u=u, scalar="rational")
    assert g["trend_decided"]
    (c,) = g["admissible"]
    assert g["stays"] == (c["mode"] == mode)
    assert g["next"] == ([] if g["stays"] else [c["mode"]])
    assert set(c["mode"]) <= set(touching(q))


@given(states(), inputs)
def test_guard_candidate_is_the_reset_then_the_flow(model, state, u):
    """An impulsive guard's candidate J gives qd⁺ = R_I,J(q, qd); a non-impulsive one gives qdd = F_J."""
    model, _ = model
    mode, q, qd = state
    g = model.guard(mode, q, qd, u=u, scalar="rational")
    (c,) = g["admissible"]
    if g["case"] == "impulsive":
        assert model.reset(mode, c["mode"], q, qd, scalar="rational")["qd"] == c["qd_plus"]
    else:
        assert model.flow(c["mode"], q, qd, u=u, scalar="rational")["qdd"] == c["qdd"]


@given(st.fractions(min_value=Fraction(1, 16), max_value=Fraction(15, 16), max_denominator=16),
       st.fractions(min_value=Fraction(1, 16), max_value=Fraction(15, 16), max_denominator=16),
       st.tuples(st.floats(-4, 4), st.floats(-4, 4)), st.tuples(st.floats(-3, 3), st.floats(-12, 0)))
def test_simulate_never_lets_a_gap_below_the_tolerance_at_an_event(chapter, a, b, qd, u):
    """From the interior, at every event (and every dense point) each gap is ≥ −2¹⁰ ε · scale, the zero
    test of docs/conventions.md §7, and each event's qd⁺ satisfies A_to qd⁺ = 0 to rounding. The input pushes down, left
    or right (with u_x > 0 runs end bouncing into the corner 23: see test_the_run_into_corner_23_is_zeno)."""
    y = -1 + 2 * a
    q = [float((y - 3) / 2 + 3 * b), float(y)]
    run = chapter.simulate([], q, list(qd), u=list(u), until=2, trajectory=True)
    assume(run["status"] in ("reached_time", "zeno"))
    for e in run["events"]:
        scale = gap_scales(e["q"])
        for k, g in gaps(e["q"]).items():
            assert g >= -2**10 * EPS * scale[k], (e, k, g)
        for k in e["to"]:  # A_J qd⁺ = 0 to rounding at the run's velocity scale (docs/conventions.md §6)
            a_, b_ = GRADIENT[k]
            speed = abs(a_ * e["qd_minus"][0]) + abs(b_ * e["qd_minus"][1])
            assert abs(a_ * e["qd_plus"][0] + b_ * e["qd_plus"][1]) <= 2**10 * EPS * (1 + speed), (e, k)
    tr = run["trajectory"]
    for qq, gg in zip(tr["q"], tr["gaps"]):
        scale = gap_scales(qq)
        assert all(g >= -2**10 * EPS * scale[k] for k, g in zip(["1", "2", "3", "4"], gg)), (qq, gg)


def test_the_run_into_corner_23_is_zeno(chapter):
    """Found by the property above with u_x > 0: `rbhd simulate examples/models/chapter.json --mode {}
    --q 0.125,-0.35 --qd -0.3333333333333333,0 --u 2,-12 --until 1.9` never returned. Impacts alternate
    between walls 3 and 2 and accumulate at the corner; the run now ends with zeno and a bracket."""
    run = chapter.simulate([], [0.125, -0.35], [-1 / 3, 0], u=[2, -12], until=1.9)
    assert run["status"] == "zeno"
    lo, hi = run["accumulation"]["lower"], run["accumulation"]["upper"]
    assert run["events"][-1]["t"] <= hi and lo <= hi <= lo + 1e-6 * hi
