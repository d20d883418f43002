#!/usr/bin/env python3
"""The chapter's example from Python: a point mass in a parallelogram with four plastic walls
(examples/models/chapter.json). Load the model, read its modes, walk its guards wall by wall and at a
corner, then simulate the execution under gravity and draw it (with matplotlib, if it is installed).

    PYTHONPATH=build/python python3 examples/python/chapter.py [drawing.png]
"""
import sys
from fractions import Fraction
from pathlib import Path

import rbhd

MODEL = Path(__file__).resolve().parents[1] / "models" / "chapter.json"

# 1. A model: the file, with its parameter m (the mass) as given; params={"m": "2"} would override it.
m = rbhd.Model(str(MODEL))
print(f"{m.name}: coordinates {m.coordinates}, walls {m.constraints}")

# 2. The modes 𝒥 (1), exactly: every set of walls the mass can touch at once, each with a witness q.
#    Numbers are Fractions in scalar="rational"; a mode is a list of constraint names, [] the empty one.
modes = m.modes(scalar="rational")
print(f"{modes['count']} modes:", ", ".join(x["label"] for x in modes["modes"]))

# 3. The guards (5)-(8): at a point of each wall, moving into it at speed 1, the guard says which
#    mode comes next, and the reset R (9) gives the velocity after the plastic impact (the normal
#    component removed). At the corner 14 = (-1, 1), moving along wall 1 into wall 4, the mass stops
#    on wall 4 with the velocity component along it (the chapter's example: qd⁺ = (-1, -2)).
walk = [
    ([], [Fraction(1, 2), 1], [0, 1]),      # onto wall 1 (y = 1) from below
    ([], [Fraction(3, 2), 0], [1, 0]),      # onto wall 2 (y = 2x - 3) from the left
    ([], [Fraction(-1, 2), -1], [0, -1]),   # onto wall 3 (y = -1) from above
    ([], [Fraction(-3, 2), 0], [-1, 0]),    # onto wall 4 (y = 2x + 3) from the right
    (["1"], [-1, 1], [-5, 0]),              # along wall 1 into the corner 14
]
def vec(xs):
    return "(" + ", ".join(str(x) for x in xs) + ")"


for mode, q, qd in walk:
    g = m.guard(mode, q, qd, scalar="rational")
    (c,) = g["admissible"]  # frictionless: exactly one admissible mode
    r = m.reset(mode, c["mode"], q, qd, scalar="rational")
    impulse = ", ".join(f"{k} = {v}" for k, v in r["impulse"].items())
    print(f"  mode {mode} at q = {vec(q)}, qd = {vec(qd)}: {g['case']} into {c['mode']}, "
          f"qd⁺ = {vec(r['qd'])}, P̂: {impulse}")

# 4. The execution from the centre with qd = (1, 0) under gravity u = (0, -10): the impacts on walls 3,
#    2, 3, then rest in the corner 34 (tests/golden/chapter_simulate.txt). trajectory=True adds the
#    dense points as numpy arrays (t, q, qd, gaps).
run = m.simulate([], [0, 0], [1, 0], u=[0, -10], until=20, trajectory=True, output_step=0.01)
for e in run["events"]:
    print(f"  t = {e['t']:.6f}: {e['from']} → {e['to']} ({e['cause']} of {e['constraint']})")
print(f"{run['status']} at t = {run['final']['t']} in mode {run['final']['mode']}, q = {run['final']['q']}")

# 5. A drawing, if matplotlib is installed: the path in the configuration plane inside the walls.
try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError:
    print("(matplotlib is not installed: no drawing)")
else:
    q = run["trajectory"]["q"]
    fig, ax = plt.subplots(figsize=(5, 4))
    ax.plot([-1, 2, 1, -2, -1], [1, 1, -1, -1, 1], "k-", lw=1)  # the walls 1, 2, 3, 4
    ax.plot(q[:, 0], q[:, 1], "b-", lw=1.5)
    ax.plot([e["q"][0] for e in run["events"]], [e["q"][1] for e in run["events"]], "ro")
    ax.set_aspect("equal"), ax.set_xlabel("x"), ax.set_ylabel("y"), ax.set_title("chapter: the execution under gravity")
    out = sys.argv[1] if len(sys.argv) > 1 else "chapter.png"
    fig.savefig(out, dpi=100)
    print(f"drawn: {out}")
