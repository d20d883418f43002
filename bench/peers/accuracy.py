#!/usr/bin/env python3
"""The table "accuracy against time" of docs/peers.md §4: scenarios of the reference suite run in
Siconos (rbhd_siconos) and MuJoCo (rbhd_mujoco) at several settings and in rbhd (double), each
compared with `rbhd compare`.

    python3 bench/peers/accuracy.py ./build [SCENARIO...]

For each scenario and setting: wall time of the run, events matched / missing / extra, the largest
|dt| of a matched event (events matched unresolved — several reference events between two candidate
rows — are counted as matched, marked "(k unresolved)", and left out of |dt|), the largest
penetration, and the largest relative state error up to the first missing or extra event. rbhd's own
row is `rbhd simulate` (double, default tolerance) written as CSV. A setting a peer cannot run (a scene
it cannot express, friction in Siconos's event-driven scheme) has no row.
"""
import json
import os
import subprocess
import sys
import tempfile
import time

BUILD = sys.argv[1]
RBHD = os.path.join(BUILD, "rbhd")
MUJOCO = os.path.join(BUILD, "rbhd_mujoco")
SICONOS = os.path.join(BUILD, "rbhd_siconos")
SCENES = sys.argv[2:] or ["ball_drop", "ball_throw", "chapter_chain", "chapter_gravity", "bar_drop_flat", "bar_drop_tilted",
                          "disk_slide_to_roll", "incline_slides", "incline_slide_to_stick", "box_tumble", "rocking_block_zeno",
                          "vgroove_simultaneous", "block_slide_3d", "ball_corner_3d", "cube_edge_3d", "pendulum_wall"]
SETTINGS = [("Siconos event-driven h 1e-3", "siconos", ["--method", "event", "--h", "0.001"]),
            ("Siconos Moreau-Jean h 1e-3", "siconos", ["--method", "moreau", "--h", "0.001"]),
            ("Siconos Moreau-Jean h 1e-4", "siconos", ["--method", "moreau", "--h", "0.0001"]),
            ("MuJoCo dt 1e-2", ["--dt", "0.01"]), ("MuJoCo dt 1e-3", ["--dt", "0.001"]), ("MuJoCo dt 1e-4", ["--dt", "0.0001"]),
            ("MuJoCo dt 1e-3 RK4", ["--dt", "0.001", "--integrator", "RK4"]),
            ("MuJoCo dt 1e-4 solref 0.002", ["--dt", "0.0001", "--solref", "0.002,1"])]
SETTINGS = [(s[0], s[1], s[2]) if len(s) == 3 else (s[0], "mujoco", s[1]) for s in SETTINGS]


def params(s):
    return [x for k, v in s["params"].items() for x in ("--param", f"{k}={v}")]


def compare(model, csv, s, gap_tol, vel_tol=0):
    p = subprocess.run([RBHD, "compare", model, csv, "--json", "--gap-tol", str(gap_tol)] + (["--vel-tol", str(vel_tol)] if vel_tol else []) +
                       (["--u", ",".join(s["u"])] if s["u"] else []) + params(s), capture_output=True, text=True)
    a = json.loads(p.stdout)
    if not a.get("ok"):
        return None, a["error"]["message"]
    return a, None


def row(name, setting, seconds, a, err):
    if a is None:
        return f"| {name} | {setting} | {seconds:.3f} | error: {err[:60]} | | | | |"
    ev = a["events"]
    matched = [e for e in ev if not e["missing"]]
    unresolved = sum(1 for e in matched if e["unresolved"])
    dt = max((abs(e["dt"]) for e in matched if not e["unresolved"]), default=0)
    note = f" ({unresolved} unresolved)" if unresolved else ""
    return (f"| {name} | {setting} | {seconds:.3f} | {len(matched)}/{len(ev)}{note} | {len(ev) - len(matched)} | {len(a['extra_events'])} | "
            f"{dt:.2e} | {a['max_penetration']['depth']:.1e} | {a['max_state_error']['before_first_difference']['relative']:.1e} |")


def main():
    out = tempfile.mkdtemp(prefix="rbhd_peers_")
    subprocess.run([RBHD, "scenarios", "export", out], check=True, capture_output=True)
    print("| scenario | simulator | wall s | events matched | missing | extra | max abs dt | max penetration | state error to 1st difference |")
    print("|---|---|---|---|---|---|---|---|---|")
    for name in SCENES:
        path = os.path.join(out, name + ".json")
        s = json.load(open(path))
        model = os.path.join(out, "models", s["model"])
        # rbhd itself, double at its default tolerance
        csv = os.path.join(out, name + "_rbhd.csv")
        cmd = [RBHD, "simulate", model, "--mode", ",".join(s["mode"]) or "{}", "--q", ",".join(s["q"]), "--qd", ",".join(s["qd"]),
               "--until", s["until"], "--csv", csv, "--zeno", "continue"]
        if s["u"]:
            cmd += ["--u", ",".join(s["u"])]
        cmd += params(s)
        t0 = time.perf_counter()
        subprocess.run(cmd, capture_output=True)
        a, err = compare(model, csv, s, 1e-6, 1e-6)
        print(row(name, "rbhd double", time.perf_counter() - t0, a, err))
        for setting, peer, args in SETTINGS:
            csv = os.path.join(out, name + "_" + peer + ".csv")
            t0 = time.perf_counter()
            with open(csv, "w") as f:
                p = subprocess.run([MUJOCO if peer == "mujoco" else SICONOS, path] + args, stdout=f, stderr=subprocess.PIPE, text=True)
            seconds = time.perf_counter() - t0
            if p.returncode != 0:
                continue  # a scene this peer cannot express
            # soft contacts (MuJoCo) rest in a penetration and settle slowly: their tolerances are wider
            a, err = compare(model, csv, s, 2e-3 if peer == "mujoco" else 1e-6, 1e-2 if peer == "mujoco" else 1e-6)
            print(row(name, setting, seconds, a, err))
        sys.stdout.flush()


if __name__ == "__main__":
    main()
