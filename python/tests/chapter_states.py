"""Hypothesis strategies for states of the chapter's model (examples/models/chapter.json): a point mass
in the parallelogram whose walls are the gaps

    1: 1 − y ≥ 0,   2: −2x + y + 3 ≥ 0,   3: y + 1 ≥ 0,   4: 2x − y + 3 ≥ 0,

with corners 12 = (2, 1), 23 = (1, −1), 34 = (−2, −1), 14 = (−1, 1). A state is drawn on a face (the
interior, a wall, a corner), in a mode I of the walls it touches, with a velocity tangent to I's walls
(A_I qd = 0), so it lies in D_I; inputs are exact rationals unless asked for floats.
"""
from fractions import Fraction

from hypothesis import strategies as st

NAMES = ["1", "2", "3", "4"]
# ∇a_k: the rows A_k of the gaps above.
GRADIENT = {"1": (0, -1), "2": (-2, 1), "3": (0, 1), "4": (2, -1)}
# Each wall from one corner to the next, q(s) = start + s·(end − start), s ∈ [0, 1].
WALLS = {"1": ((-1, 1), (2, 1)), "2": ((1, -1), (2, 1)), "3": ((-2, -1), (1, -1)), "4": ((-2, -1), (-1, 1))}


def gaps(q):
    x, y = q
    return {"1": 1 - y, "2": -2 * x + y + 3, "3": y + 1, "4": 2 * x - y + 3}


def gap_scales(q):
    """The size of the terms that form each gap (docs/conventions.md §7's zero-test scale)."""
    x, y = (abs(v) for v in q)
    return {"1": y + 1, "2": 2 * x + y + 3, "3": y + 1, "4": 2 * x + y + 3}


def touching(q):
    return [k for k, g in gaps(q).items() if g == 0]


def velocity(q_like):
    return st.tuples(q_like, q_like)


def tangent_velocity(mode, qd):
    """qd made to satisfy A_I qd = 0: unchanged for [], along the wall for one wall, zero at a corner."""
    if not mode:
        return qd
    if len(mode) == 2:
        return (0 * qd[0], 0 * qd[1])
    a, b = GRADIENT[mode[0]]
    return (b * (b * qd[0] - a * qd[1]), -a * (b * qd[0] - a * qd[1]))  # (b, −a)·((b, −a)·qd)


numbers = st.fractions(min_value=-6, max_value=6, max_denominator=8)
unit = st.one_of(st.sampled_from([Fraction(0), Fraction(1)]), st.fractions(min_value=0, max_value=1, max_denominator=8))
inner = st.fractions(min_value=Fraction(1, 16), max_value=Fraction(15, 16), max_denominator=16)


@st.composite
def points(draw):
    """A point of the closed parallelogram, on each face with a fair chance."""
    face = draw(st.sampled_from(["interior", "1", "2", "3", "4", "corner"]))
    if face == "interior":
        y = -1 + 2 * draw(inner)
        return ((y - 3) / 2 + 3 * draw(inner), y)
    if face == "corner":
        return draw(st.sampled_from([(Fraction(2), Fraction(1)), (Fraction(1), Fraction(-1)),
                                     (Fraction(-2), Fraction(-1)), (Fraction(-1), Fraction(1))]))
    (x0, y0), (x1, y1) = WALLS[face]
    s = draw(unit)
    return (x0 + s * (x1 - x0), y0 + s * (y1 - y0))


@st.composite
def states(draw):
    """(mode, q, qd) with (q, qd) ∈ D_mode, the mode a subset of the touching walls; exact Fractions."""
    q = draw(points())
    T = touching(q)
    mode = draw(st.sampled_from([[]] + [[k] for k in T] + ([T] if len(T) == 2 else [])))
    qd = tangent_velocity(mode, draw(velocity(numbers)))
    return mode, list(q), list(qd)


inputs = st.tuples(numbers, numbers).map(list)
