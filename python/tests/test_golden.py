"""The chapter's golden answers (tests/golden/, the command line's) from Python, with Python's types."""
import math
from fractions import Fraction

from conftest import as_json, golden_json


def test_modes_are_the_chapters_nine_with_exact_witnesses(chapter):
    a = chapter.modes(scalar="rational")
    assert as_json(a) == golden_json("chapter_modes.json")
    assert a["count"] == 9 and a["exact"] is True
    assert [m["mode"] for m in a["modes"]][:2] == [[], ["1"]]  # [] is the empty mode
    assert all(isinstance(x, Fraction) for m in a["modes"] for x in m["witness"]["q"])


def test_guard_at_corner_14_is_the_impact_into_wall_4(chapter):
    a = chapter.guard(["1"], [-1, 1], [-5, 0], scalar="rational")
    assert as_json(a) == golden_json("chapter_guard_1_4.json")
    (c,) = a["admissible"]
    assert c["mode"] == ["4"] and c["qd_plus"] == [Fraction(-1), Fraction(-2)] and c["impulse"] == {"4": Fraction(2)}
    assert a["case"] == "impulsive" and a["next"] == [["4"]] and a["stays"] is False


def test_reset_1_to_4_matches_the_golden_text(chapter):
    a = chapter.reset(["1"], ["4"], [-1, 1], [-5, 0], scalar="rational")  # tests/golden/chapter_reset_1_4.txt
    assert a["q"] == [-1, 1] and a["qd"] == [-1, -2] and a["impulse"] == {"4": 2}
    assert a["motion_unique"] and a["force_unique"]


def test_transitions_and_achievable_counts(chapter):
    assert chapter.transitions()["count"] == 40  # tests/golden/chapter_transitions.txt
    g = chapter.achievable(u=[0, -10], scalar="rational")  # tests/golden/chapter_achievable_gravity.txt
    assert g["count"] == 23
    first = g["achievable"][0]
    assert (first["from"], first["to"], first["case"]) == ([], ["1"], "impulsive")
    assert first["witness"] == {"q": [Fraction(-1, 2), 1], "qd": [0, 1]}


def test_simulate_the_chapters_execution(chapter):
    """tests/golden/chapter_simulate.txt: walls 3, 2, 3, then the corner 34 at rest; the first impact at
    t = 1/√5 (the fall y = −5t² from 0 to −1 with x = t)."""
    a = chapter.simulate([], [0, 0], [1, 0], u=[0, -10], until=20)
    assert a["status"] == "reached_time" and a["message"] == ""
    assert [(e["from"], e["to"]) for e in a["events"]] == [([], ["3"]), (["3"], ["2"]), (["2"], ["3"]), (["3"], ["3", "4"])]
    # the doubles nearest 1/√5, 1 and 1.1, and one ulp below 16.1 (proofs/simulate_method.md (j): the roots
    # asked again in mp50)
    assert [e["t"] for e in a["events"]] == [0.4472135954999579, 1.0, 1.1, 16.099999999999998]
    assert math.isclose(a["events"][0]["t"], 1 / math.sqrt(5), rel_tol=1e-15)
    assert a["final"] == {"mode": ["3", "4"], "q": [-2.0, -1.0], "qd": [0.0, 0.0], "t": 20.0}
    assert a["stats"]["events"] == 4 and a["stats"]["steps"] == 9
