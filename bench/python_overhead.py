#!/usr/bin/env python3
"""The Python module's overhead per call (benchmark, not a test): the time of `Model.guard` (and
`flow`) from Python minus the time of its C++ part alone — Oracle::write of the same request into the
answer tape, timed in C++ by Model._time_core — so what remains is the cost of the Python layer:
reading the arguments, building the request, playing the answer back as Python values.

    PYTHONPATH=build/python python3 bench/python_overhead.py [examples/models] [repeats]

Requests: the guards of bench/throughput.cpp on chapter.json, in double and in rational; flow on
two_link_arm.json. Each figure is the best of 30 runs of `repeats` calls of each request (default
1000), the Python runs and the C++ runs interleaved, so a busy machine slows both alike.
"""
import sys
import time
from pathlib import Path

import rbhd

models = Path(sys.argv[1] if len(sys.argv) > 1 else "examples/models")
repeats = int(sys.argv[2]) if len(sys.argv) > 2 else 1000

GUARDS = [
    dict(mode=["1"], q=[-1, 1], qd=[-5, 0]),
    dict(mode=[], q=[0.5, 1], qd=[0.25, 2]),
    dict(mode=["1"], q=[0.5, 1], qd=[1, 0], u=[0, -1]),
    dict(mode=["1", "2"], q=[2, 1], qd=[0, 0], u=[-1, 1]),
    dict(mode=[], q=[0, 0], qd=[1, 1], u=[0, -9.81]),
]
FLOWS = [dict(mode=[], q=[0.5, 1], qd=[1, -1], u=[1, -2]), dict(mode=[], q=[-0.3, 2], qd=[0.2, 0.1], u=[0, 0])]


def per_call(f, n):
    start = time.perf_counter()
    for _ in range(n):
        f()
    return (time.perf_counter() - start) / n


def case(model, op, requests, scalar):
    method = getattr(model, op)
    python, core = [float("inf")] * len(requests), [float("inf")] * len(requests)
    for _ in range(30):
        for i, r in enumerate(requests):
            rest = {k: v for k, v in r.items() if k not in ("mode", "q", "qd")}
            python[i] = min(python[i], per_call(lambda: method(r["mode"], r["q"], r["qd"], scalar=scalar, **rest), repeats))
            core[i] = min(core[i], model._time_core(op, repeats, scalar=scalar, **r))
    return sum(python) / len(requests), sum(core) / len(requests)


chapter = rbhd.Model(str(models / "chapter.json"))
arm = rbhd.Model(str(models / "two_link_arm.json"))
print("| call | from Python | C++ part (Oracle::write) | Python overhead |")
print("|---|---|---|---|")
for label, model, op, requests, scalar in [
    ("guard, chapter.json, double", chapter, "guard", GUARDS, "double"),
    ("guard, chapter.json, rational", chapter, "guard", GUARDS, "rational"),
    ("flow, two_link_arm.json, double", arm, "flow", FLOWS, "double"),
]:
    python, core = case(model, op, requests, scalar)
    print(f"| {label} | {python * 1e6:.2f} µs | {core * 1e6:.2f} µs | {(python - core) * 1e6:.2f} µs |")
