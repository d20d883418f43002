#!/usr/bin/env python3
"""Start-up of the rbhd command line against an empty C++ program (bench/empty.cpp, linked against
libstdc++): the best and the median of N interleaved runs of each command, and the difference of the
best times (the least disturbed runs). Wall time of fork + exec + run + exit, measured the same way
for both, so the difference is what rbhd adds.

    python3 bench/startup.py [build dir = build] [runs = 40]
"""
import os
import statistics
import subprocess
import sys
import time

build = sys.argv[1] if len(sys.argv) > 1 else "build"
runs = int(sys.argv[2]) if len(sys.argv) > 2 else 40
models = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "examples", "models")
rbhd = os.path.join(build, "rbhd")
commands = {
    "empty C++ program": [os.path.join(build, "rbhd_empty")],
    "rbhd --help": [rbhd, "--help"],
    "rbhd check ball.json": [rbhd, "check", os.path.join(models, "ball.json")],
    "rbhd guard chapter.json": [rbhd, "guard", os.path.join(models, "chapter.json"), "--mode", "1", "--q", "-1,1", "--qd", "-5,0"],
    "rbhd simulate chapter.json": [rbhd, "simulate", os.path.join(models, "chapter.json"), "--mode", "{}", "--q", "0,0",
                                   "--qd", "1,0", "--u", "0,-10", "--until", "20"],
}
times = {name: [] for name in commands}
for _ in range(runs):
    for name, argv in commands.items():  # interleaved: a disturbance hits every command alike
        start = time.perf_counter()
        subprocess.run(argv, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, check=name != "rbhd --help")
        times[name].append(time.perf_counter() - start)
base = min(times["empty C++ program"])
print(f"{'command':32} {'best ms':>8} {'median ms':>10} {'best − empty ms':>16}")
for name, t in times.items():
    print(f"{name:32} {1e3 * min(t):8.3f} {1e3 * statistics.median(t):10.3f} {1e3 * (min(t) - base):16.3f}")
