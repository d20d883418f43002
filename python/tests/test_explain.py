"""Explanations from Python (docs/protocol.md §4.12): the keywords explain and why pass through."""
from fractions import Fraction


def test_guard_explain_lists_every_candidate_of_the_scope(chapter):
    a = chapter.guard(["1"], [-1, 1], [-5, 0], scalar="rational", explain=True)  # chapter (35), (39)
    candidates = {"".join(c["mode"]) or "0": c for c in a["candidates"]}
    assert set(candidates) == {"0", "1", "4", "14"}
    assert [c["mode"] for c in a["candidates"] if c["admissible"]] == [["4"]]
    (fails,) = [d for d in candidates["14"]["conditions"] if not d["holds"]]
    assert fails["what"] == "U_1(P̂_14) ≥ 0" and fails["value"] == Fraction(-5, 2) and fails["equation"] == "(5)"
    assert [c["holds"] for c in a["why_case"]] == [False, True]  # A_4 qd = -10 < 0: an impact on 4


def test_achievable_why_gives_a_reason_for_each_missing_pair(chapter):
    g = chapter.achievable(u=[0, -10], scalar="rational", why=True)
    assert g["count"] == 23 and len(g["not_achievable"]) == 17
    assert all(n["reason"] and n["certificate"] for n in g["not_achievable"])


def test_reset_explain_warns_outside_its_guard(chapter):
    a = chapter.reset(["1"], ["2"], [2, 1], [1, 0], scalar="rational", explain=True)
    assert a["in_guard"] is False and "sends it to 12" in a["warning"]
