"""The module's own contract (docs/python.md): the values it accepts and returns, rbhd.Error, silence
on stdout, the GIL released during long ops, and one model shared by threads."""
import threading
import time
from decimal import Decimal
from fractions import Fraction

import numpy as np
import pytest

import rbhd
from conftest import CHAPTER, MODELS


def test_error_is_a_value_error_with_the_protocols_code(chapter):
    assert issubclass(rbhd.Error, ValueError)
    with pytest.raises(rbhd.Error) as e:
        chapter.flow(["1"], [0, 0], [0, 0])
    assert e.value.code == "state_not_in_domain" and str(e.value) == e.value.message and "1" in e.value.message


@pytest.mark.parametrize("path, params, code", [
    (str(MODELS / "no_such_model.json"), {}, "model_invalid"),
    (CHAPTER, {"mass": "2"}, "unknown_name"),
    (CHAPTER, {"m": "two"}, "not_a_number"),
])
def test_a_model_that_does_not_load_raises(path, params, code):
    with pytest.raises(rbhd.Error) as e:
        rbhd.Model(path, params=params)
    assert e.value.code == code


@pytest.mark.parametrize("value, code", [
    (float("nan"), "not_a_number"), (float("inf"), "not_a_number"), (object(), "parse_error"), ({1: 2}, "parse_error"),
])
def test_values_the_protocol_cannot_carry_are_errors(chapter, value, code):
    with pytest.raises(rbhd.Error) as e:
        chapter.domain([], [value, 0], [0, 0])
    assert e.value.code == code and "q" in str(e.value)


def test_op_and_id_are_not_keywords(chapter):
    for k in ("op", "id"):
        with pytest.raises(rbhd.Error) as e:
            chapter.check(**{k: 1})
        assert e.value.code == "usage"


def test_numbers_in_every_spelling_give_one_answer(chapter):
    third = chapter.flow([], [0, 0], [0, 0], u=[1, Fraction(1, 3)], scalar="rational")
    for u in ([1, "1/3"], (1, "2/6"), np.array([Fraction(1), Fraction(1, 3)], dtype=object), [np.int64(1), "1/3"]):
        assert chapter.flow([], [0, 0], [0, 0], u=u, scalar="rational") == third
    assert third["qdd"] == [1, Fraction(1, 3)] and all(type(x) is Fraction for x in third["qdd"])
    assert chapter.flow([], [Decimal("0.5"), 0], [0, 0], scalar="rational")["qdd"] == [0, 0]
    assert chapter.flow([], np.zeros(2), (0, 0), u=np.array([1.0, 0.5]))["qdd"] == [1.0, 0.5]
    big = chapter.domain([], [0, 0], [10**30, 0], scalar="rational")  # beyond 64 bits, exact
    assert big["in_domain"]


def test_answers_in_each_scalar_have_their_type(chapter):
    kw = dict(u=[1, "1/3"])
    assert type(chapter.flow([], [0, 0], [0, 0], **kw)["qdd"][1]) is float
    for scalar, digits in (("mp50", 50), ("mp100", 100)):
        x = chapter.flow([], [0, 0], [0, 0], scalar=scalar, **kw)["qdd"][1]
        assert isinstance(x, str) and x.startswith("0.333") and x.count("3") >= digits - 2
    assert type(chapter.flow([], [0, 0], [0, 0], scalar="rational", **kw)["qdd"][1]) is Fraction


def test_auto_answers_in_rational_are_fractions(chapter):
    # The default scalar `auto` answers modes, transitions and achievable of a polyhedral model in
    # rational (the answer says so): their numbers are Fractions, as if rational had been asked for.
    modes = chapter.modes()
    assert modes["scalar"] == "rational"
    assert modes["modes"][1]["witness"]["q"] == [Fraction(-1, 2), 1]
    assert all(type(x) is Fraction for x in modes["excluded"][0]["farkas"])
    achievable = chapter.achievable(u=[0, -1])
    assert achievable["scalar"] == "rational"
    assert type(achievable["achievable"][0]["margin"]) is Fraction
    assert type(chapter.modes(scalar="double")["modes"][1]["witness"]["q"][0]) is float


def test_trajectory_is_numpy_columns(chapter):
    a = chapter.simulate([], [0, 0], [1, 0], u=[0, -10], until=1, trajectory=True)
    tr = a["trajectory"]
    n = len(tr["t"])
    assert n > 2 and tr["t"].dtype == np.float64 and tr["q"].shape == (n, 2) and tr["qd"].shape == (n, 2)
    assert tr["gaps"].shape == (n, 4) and tr["j"].dtype == np.int64 and len(tr["mode"]) == n == len(tr["lambda"])
    assert np.all(np.diff(tr["t"]) >= 0) and tr["t"][-1] == 1.0
    assert "trajectory" not in chapter.simulate([], [0, 0], [1, 0], until=1)


def test_model_attributes(chapter):
    assert chapter.coordinates == ["x", "y"] and chapter.inputs == ["ux", "uy"]
    assert chapter.constraints == ["1", "2", "3", "4"] and chapter.polyhedral and chapter.name == "chapter-example"


def test_nothing_is_printed(chapter, capfd):
    chapter.simulate([], [0, 0], [1, 0], u=[0, -10], until=20, trajectory=True)
    chapter.guard(["1"], [-1, 1], [-5, 0], scalar="rational")
    with pytest.raises(rbhd.Error):
        chapter.simulate([], [0, 0], [1, 0], until=1, scalar="rational")
    out, _ = capfd.readouterr()
    assert out == ""


def test_simulate_releases_the_gil(chapter):
    """While one thread simulates (mp100, long), another runs Python; with the GIL held it could not."""
    started, done, ticks = threading.Event(), threading.Event(), [0]

    def run():
        started.set()
        chapter.simulate([], [0, 0], [1, 0], u=[0, -10], until=3, scalar="mp100", max_step="0.01")
        done.set()

    t = threading.Thread(target=run)
    t.start()
    started.wait()
    time.sleep(0.002)  # the simulation is under way: several ms in mp100
    while not done.is_set():
        ticks[0] += 1
    t.join()
    assert ticks[0] > 1000


def test_one_model_shared_by_threads(chapter):
    expected = chapter.guard(["1"], [-1, 1], [-5, 0], scalar="rational")
    results = []

    def work():
        for _ in range(20):
            results.append(chapter.guard(["1"], [-1, 1], [-5, 0], scalar="rational"))
            chapter.simulate([], [0, 0], [1, 0], u=[0, -10], until=2)

    threads = [threading.Thread(target=work) for _ in range(3)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert len(results) == 60 and all(r == expected for r in results)


def test_ill_conditioned_roots_are_asked_again_in_mp50(chapter):
    """A grazing approach whose gap falls at 1.4e-4 at the root (docs/accuracy.md §2,
    proofs/simulate_method.md (j)): by default the root is asked again of the model in mp50 and is the
    double nearest the exact root t₋ = (v − √(v² − 10))/10 of the double start; with refine=False it is
    the dense output's (2.1e-12 off)."""
    import decimal
    import math
    vy = math.sqrt(20 * (0.5 + 1e-9))
    with decimal.localcontext() as c:
        c.prec = 50
        v = Decimal(vy)
        exact = (v - (v * v - 10).sqrt()) / 10
        error = lambda a: abs(Decimal(a["events"][0]["t"]) - exact) / exact
        refined = chapter.simulate([], [0, 0.5], [0, vy], u=[0, -10], until=0.5)
        plain = chapter.simulate([], [0, 0.5], [0, vy], u=[0, -10], until=0.5, refine=False)
        assert refined["stats"]["refinements"] >= 1 and plain["stats"]["refinements"] == 0
        assert error(refined) <= Decimal("2.2e-16")
        assert error(plain) > Decimal("1e-14")
