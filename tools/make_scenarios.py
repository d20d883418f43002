#!/usr/bin/env python3
"""Generates the reference scenario suite, scenarios/NAME.json (docs/peers.md §3, "The reference scenarios").

    python3 tools/make_scenarios.py ./build/rbhd [NAME...]
    python3 tools/make_scenarios.py --table        # the table of docs/peers.md §3, from scenarios/*.json

Each scenario is an execution of a model of examples/models from an initial mode and state under a
constant input, to a horizon. Its reference answer is rbhd's execution in mp100 (cpp_bin_float_100)
at integration tolerance 1e-40, written to 30 significant digits, and, where one exists, checked here
against a closed form or a quadrature evaluated with mpmath at 40 digits (the scenario says which and
to how many digits they agree; the tool fails if fewer than 25). `rbhd scenarios check` re-runs every
scenario in double against the stored answer (ctest scenarios_check).
"""
import json
import math
import os
import subprocess
import sys

import mpmath as mp

mp.mp.dps = 40
ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
VERSION = 1
DIGITS = 30


def d30(x):
    return mp.nstr(mp.mpf(x), DIGITS, strip_zeros=False, min_fixed=-5, max_fixed=5) if x is not None else None


G = mp.mpf("9.81")


# ---- closed forms and quadratures (mpmath, 40 digits): each returns {path-in-answer: value} ----

def ball_drop(h, vx=0, vy=0):
    def f():
        t = (vy + mp.sqrt(vy * vy + 2 * G * h)) / G
        return {("events", 0, "t"): t, ("events", 0, "qd_plus", 0): mp.mpf(vx), ("events", 0, "qd_plus", 1): 0}
    return f


def flat_bar(h):
    return lambda: {("events", 0, "t"): mp.sqrt(2 * h / G)}


def tilted_bar(y0, l, th):
    return lambda: {("events", 0, "t"): mp.sqrt(2 * (y0 - l * mp.sin(th)) / G)}


def disk_roll(v0, mu):
    # floor friction decelerates x at mu g and spins phi up at 2 mu g / r: rolling when v0 - mu g t = 2 mu g t.
    return lambda: {("events", 0, "t"): v0 / (3 * mu * G), ("events", 0, "qd_plus", 0): v0 * 2 / 3}


def incline_slide(alpha, mu, T, v0):
    a = G * (mp.sin(alpha) - mu * mp.cos(alpha))
    return lambda: {("final", "q", 0): a * T * T / 2 + v0 * T, ("final", "qd", 0): a * T + v0}


def incline_to_stick(alpha, mu, v0):
    a = G * (mu * mp.cos(alpha) - mp.sin(alpha))  # deceleration while sliding down
    return lambda: {("events", 0, "t"): v0 / a, ("final", "q", 0): v0 * v0 / (2 * a)}


def grazing(v0, d, w=2):
    return lambda: {("events", 0, "t"): mp.asin(d * w / v0) / w, ("events", 0, "qd_plus", 0): 0}


def chapter_chain():
    s2 = mp.sqrt(2)
    return lambda: {("events", 0, "t"): 2 - s2, ("events", 2, "t"): 4 - s2, ("events", 3, "t"): 4}


def block3d(vx, vz, mu):
    return lambda: {("events", 0, "t"): min(abs(vx), abs(vz)) / (mu * G), ("events", 1, "t"): max(abs(vx), abs(vz)) / (mu * G)}


def pendulum_elliptic(th0, d, l=1):
    # from rest at th0 < 0 to sin θ = d/l: with sin(θ/2) = k sin φ, k = sin(|θ0|/2), ω = √(g/l),
    # t = (F(φ₁ | k²) + K(k²)) / ω, φ₁ = asin(sin(θ₁/2)/k); checked against the quadrature ∫ dθ/θ̇ too.
    k = mp.sin(abs(th0) / 2)
    th1 = mp.asin(mp.mpf(d) / l)
    t = (mp.ellipf(mp.asin(mp.sin(th1 / 2) / k), k * k) + mp.ellipk(k * k)) / mp.sqrt(G / l)
    quad = mp.quad(lambda th: 1 / mp.sqrt(2 * G / l * (mp.cos(th) - mp.cos(th0))), [th0, 0, th1])
    assert abs(quad - t) < mp.mpf(10) ** -20, (quad, t)
    return lambda: {("events", 0, "t"): t}


def ball_corner(vx, vz, mu, z0):
    # the wall z = 0 first, at t = z0/|vz|: the pyramid's two rows each take μ P_n (the ball slides along
    # the wall in both), P_n = |vz|: qd⁺ = (vx + μ|vz|, vy + μ|vz|, 0) with vy = −g t.
    def f():
        t = z0 / abs(vz)
        return {("events", 0, "t"): t, ("events", 0, "qd_plus", 0): vx + mu * abs(vz),
                ("events", 0, "qd_plus", 1): -G * t + mu * abs(vz), ("events", 0, "qd_plus", 2): 0}
    return f


# ---- the scenarios ----

S = []


def scenario(name, model, mode, q, qd, until, hard, u=None, closed=None, closed_text=None, params=None, double_tol="1e-10",
             check_events=None, tol="1e-40", extra=None, scalar="mp100"):
    S.append(dict(scalar=scalar, name=name, model=model, mode=mode, q=q, qd=qd, u=u or [], until=until, hard=hard, closed=closed,
                  closed_text=closed_text, params=params or {}, double_tol=double_tol, check_events=check_events, tol=tol,
                  extra=extra or []))


scenario("chapter_gravity", "chapter", [], ["0", "0"], ["1", "0"], "4",
         "the chapter's execution under gravity u = (0, −10): an impact on wall 3, the corner of 2 and 3 lifting off 3 into {2}, the return onto 3",
         u=["0", "-10"], closed=lambda: {("events", 0, "t"): mp.sqrt(5) / 5, ("events", 1, "t"): 1, ("events", 1, "qd_plus", 0): mp.mpf(1) / 5,
                                        ("events", 1, "qd_plus", 1): mp.mpf(2) / 5, ("events", 2, "t"): mp.mpf(11) / 10,
                                        ("events", 2, "qd_plus", 0): mp.mpf(-1) / 5},
         closed_text="closed form (proofs/simulate_chapter.md §A): t = √5/5, 1 (qd⁺ = (1/5, 2/5)), 11/10 (qd⁺ = (−1/5, 0))")
scenario("chapter_chain", "chapter", [], ["0", "0"], ["1/2", "-2"], "5",
         "an instantaneous chain: an impact into {3} and, at the same instant, liftoff to {} (j = 1, 2), then wall 1 and the corner",
         u=["0", "1"], closed=chapter_chain(), closed_text="closed form: t = 2 − √2, 4 − √2, 4")
scenario("chapter_corner", "chapter", [], ["0", "0"], ["3", "4"], "1",
         "a straight flight into the corner of walls 1 and 2: a simultaneous impact of two walls at one point",
         u=["0", "0"], closed=lambda: {("events", 0, "t"): mp.mpf(1) / 4}, closed_text="closed form: t = 1/4 (the corner (3/4, 1))")
scenario("ball_drop", "ball", [], ["0", "1"], ["0", "0"], "1", "the simplest impact: a free fall and a plastic stop",
         closed=ball_drop(1), closed_text="closed form: t = √(2h/g)")
scenario("ball_throw", "ball", [], ["0", "1"], ["3/2", "2"], "2", "a throw: the impact keeps the tangential velocity (frictionless floor)",
         closed=ball_drop(1, mp.mpf(3) / 2, 2), closed_text="closed form: t = (v + √(v² + 2gh))/g, ẋ⁺ = ẋ⁻")
scenario("bar_drop_flat", "bar", [], ["0", "1", "0"], ["0", "0", "0"], "1",
         "simultaneous impacts: both ends of a level bar touch at once (the guard must see both, one scope)",
         closed=flat_bar(1), closed_text="closed form: t = √(2y₀/g) (the gaps are y ∓ l sin θ)")
scenario("bar_drop_tilted", "bar", [], ["0", "1", "3/10"], ["0", "0", "0"], "1",
         "one end lands, the bar pivots on it and the other end lands: two impacts, nonlinear gaps",
         closed=tilted_bar(1, mp.mpf(1) / 2, mp.mpf(3) / 10), closed_text="closed form (first impact): t = √(2(y₀ − l sin θ₀)/g)")
scenario("box_tumble", "box", [], ["0", "3/5", "1/2"], ["2", "0", "3"], "3",
         "a box with friction thrown spinning: impacts, stick/slip, rocking, tumbling to rest on one face")
scenario("disk_slide_to_roll", "disk", ["floor"], ["0", "1/2", "0"], ["3", "0", "0"], "1",
         "sliding turns to rolling (slip_to_stick) where the contact point's velocity reaches zero",
         closed=disk_roll(3, mp.mpf(3) / 10), closed_text="closed form: t = v₀/(3μg), ẋ⁺ = 2v₀/3")
scenario("incline_sticks", "incline", ["plane", "slope"], ["0", "0"], ["0", "0"], "1",
         "a block at rest on an incline with tan α < μ stays stuck (no event): the friction force is interior to the cone",
         closed=lambda: {("final", "q", 0): 0, ("final", "qd", 0): 0}, closed_text="closed form: rest")
scenario("incline_slides", "incline", ["plane"], ["0", "0"], ["1/10", "0"], "1",
         "a block on a steep incline (tan α > μ) slides down with a = g(sin α − μ cos α)",
         params={"alpha": "3/5"}, closed=incline_slide(mp.mpf(3) / 5, mp.mpf(1) / 2, 1, mp.mpf(1) / 10), closed_text="closed form: s = ½at² + v₀t")
scenario("incline_slide_to_stick", "incline", ["plane"], ["0", "0"], ["1", "0"], "1",
         "a block sliding down a gentle incline (tan α < μ) decelerates and sticks: a slip_to_stick event",
         closed=incline_to_stick(mp.mpf(3) / 10, mp.mpf(1) / 2, 1), closed_text="closed form: t = v₀/(g(μ cos α − sin α))")
scenario("painleve_inconsistent", "painleve", ["n"], ["0", "0"], ["-1", "0"], "1",
         "Painlevé, inconsistent: sliding left with μ = 2 under f = (1, 0) no mode is admissible; the answer is the status",
         u=["1", "0"], closed=lambda: {("status",): "no_admissible_mode", ("admissible",): []},
         closed_text="proofs/painleve.md: the admissible set is empty")
scenario("painleve_indeterminate", "painleve", ["n"], ["0", "0"], ["-1", "0"], "1",
         "Painlevé, indeterminate: with f = (0, 1) both liftoff {} and sliding {n} are admissible; the answer is the set",
         u=["0", "1"], closed=lambda: {("status",): "ambiguous", ("admissible",): [[], ["n"]]},
         closed_text="proofs/painleve.md: the admissible set is {{}, {n}}")
def on_corner(w, h, th):  # y with the corner L exactly on the floor, to 110 digits (mp100 checks the start strictly)
    with mp.workdps(120):
        w, h, th = (mp.mpf(x[0]) / x[1] for x in (w, h, th))
        return mp.nstr(w * mp.sin(th) + h * mp.cos(th), 110)


scenario("rocking_block_zeno", "rocking_block", ["L", "Lt"], ["0", on_corner((1, 2), (1, 1), (1, 10)), "1/10"], ["0", "0", "0"], "3",
         "a rocking block: impacts alternate between the corners and accumulate (Zeno); the answer is a bracket of t∞",
         check_events=6)
scenario("grazing_oscillator", "oscillator_wall", [], ["0"], ["1001/1000"], "1",
         "a grazing approach: an oscillator whose amplitude exceeds the wall distance by 0.1%, an impact at speed 0.045",
         closed=grazing(mp.mpf(1001) / 1000, mp.mpf(1) / 2), closed_text="closed form: t = asin(dω/v₀)/ω")
scenario("grazing_miss", "oscillator_wall", [], ["0"], ["999/1000"], "2",
         "a near miss: the amplitude is 0.1% short of the wall, the gap dips to 5e-4 and no event may be found",
         closed=lambda: {("final", "q", 0): mp.mpf(999) / 2000 * mp.sin(4)}, closed_text="closed form: x = (v₀/ω) sin ωt, no event")
scenario("pendulum_wall", "pendulum_wall", [], ["-4/5"], ["0"], "2",
         "a pendulum released from rest hits a plastic wall, stops, and swings back",
         u=["0"], closed=pendulum_elliptic(mp.mpf(-4) / 5, mp.mpf(1) / 2),
         closed_text="closed form (elliptic): t = (F(φ₁|k²) + K(k²))/ω, k = sin(θ₀/2); and the quadrature ∫ dθ/θ̇ to 20 digits")
scenario("double_pendulum_wall", "double_pendulum_wall", [], ["0", "1/2"], ["2", "1"], "1.5",
         "a double pendulum whose tip strikes a frictional wall: nonlinear mass matrix, stick/slip at the wall")
scenario("vgroove_simultaneous", "vgroove", [], ["0", "1"], ["0", "0"], "1",
         "a point dropped onto the vertex of a V-groove: two frictional walls hit at once, the corner's cone",
         closed=lambda: {("events", 0, "t"): mp.sqrt(2 / G)}, closed_text="closed form: t = √(2h/g)")
scenario("ball_corner_3d", "ball_corner_3d", [], ["1/2", "1", "1/2"], ["-1", "0", "-2"], "1.5",
         "3-D: a ball thrown into the corner of a floor and two walls, friction pyramids on all three: a sliding impact on a wall, then the floor while touching it",
         closed=ball_corner(-1, -2, mp.mpf(3) / 10, mp.mpf(1) / 2),
         closed_text="closed form (first impact, the wall z = 0): t = z₀/|v_z|, qd⁺ = (v_x + μ|v_z|, v_y + μ|v_z|, 0)")
scenario("block_slide_3d", "block_3d", ["floor"], ["0", "0", "0"], ["2", "0", "-1"], "1",
         "3-D: a block slides to rest under a friction pyramid: each tangential row sticks on its own (two slip_to_stick events)",
         closed=block3d(2, -1, mp.mpf(2) / 5), closed_text="closed form: t = |v_z|/(μg), |v_x|/(μg)")
scenario("cube_edge_3d", "cube_edge_3d", [], ["0", "1/2", "0", "7/10"], ["1", "0", "1/2", "0"], "3/5",
         "3-D: a cube falls onto an edge while sliding along it, pivots onto a face, and slides to rest under friction pyramids",
         tol="1e-45")  # at 1e-40 mp100 stops with step_failure at t = 0.3987 (BLx's slip crosses back at once: an open bug); 1e-35 and 1e-45 agree to 33 digits


def run(rbhd, s, scalar, tol):
    path = os.path.join(ROOT, "examples", "models", s["model"] + ".json")
    cmd = [rbhd, "simulate", path, "--scalar", scalar, "--mode", ",".join(s["mode"]) or "{}", "--q", ",".join(s["q"]),
           "--qd", ",".join(s["qd"]), "--until", s["until"], "--json"]
    if tol:
        cmd += ["--tol", tol]
    if s["u"]:
        cmd += ["--u", ",".join(s["u"])]
    for k, v in s["params"].items():
        cmd += ["--param", f"{k}={v}"]
    p = subprocess.run(cmd, capture_output=True, text=True, timeout=3600)
    if not p.stdout.strip():
        raise SystemExit(f"{s['name']}: {' '.join(cmd)}: {p.stderr}")
    a = json.loads(p.stdout)
    if not a.get("ok"):
        raise SystemExit(f"{s['name']}: {a}")
    return a


def answer(a):
    v = lambda xs: [d30(x) for x in xs]
    r = {"status": a["status"], "final": {"t": d30(a["final"]["t"]), "mode": a["final"]["mode"], "q": v(a["final"]["q"]),
                                          "qd": v(a["final"]["qd"])},
         "events": [{"t": d30(e["t"]), "from": e["from"], "to": e["to"], "cause": e["cause"], "qd_plus": v(e["qd_plus"])} for e in a["events"]]}
    if "admissible" in a:
        r["admissible"] = [c["mode"] for c in a["admissible"]]
    if a.get("accumulation"):
        r["accumulation"] = {"lower": d30(a["accumulation"]["lower"]), "upper": d30(a["accumulation"]["upper"])}
    return r


def get(r, path):
    for p in path:
        r = r[p]
    return mp.mpf(r)


def table():
    """The table of the suite in docs/peers.md §3, from the stored scenario files."""
    print("| scenario | model | answer | events | reference | cross-check | what makes it hard |")
    print("|---|---|---|---|---|---|---|")
    for s in S:
        with open(os.path.join(ROOT, "scenarios", s["name"] + ".json")) as f:
            x = json.load(f)
        a, c = x["answer"], x["cross_check"]
        digits = f" ({c['agrees_to_digits']} digits)" if "agrees_to_digits" in c else ""
        extra = f", t∞ ∈ [{a['accumulation']['lower'][:12]}, {a['accumulation']['upper'][:12]}]" if "accumulation" in a else ""
        extra += f", admissible {a['admissible']}" if "admissible" in a else ""
        cells = [f"`{x['name']}`", x["model"], a["status"] + extra, str(len(a["events"])), x["computed_with"].replace("rbhd simulate ", ""),
                 c["method"] + digits + (" (exactly)" if "agrees" in c else ""), x["hard"]]
        print("| " + " | ".join(c.replace("|", "\\|") for c in cells) + " |")


def main():
    if sys.argv[1:] == ["--table"]:
        return table()
    rbhd = sys.argv[1]
    only = set(sys.argv[2:])
    os.makedirs(os.path.join(ROOT, "scenarios"), exist_ok=True)
    for s in S:
        if only and s["name"] not in only:
            continue
        a = answer(run(rbhd, s, s["scalar"], s["tol"]))
        if a["status"] in ("step_failure", "instantaneous_cycle"):
            raise SystemExit(f"{s['name']}: the {s['scalar']} execution stops with {a['status']}: no reference answer")
        cross = {"method": s["closed_text"] or f"none (no closed form; the {s['scalar']} execution alone)"}
        if s["closed"]:
            worst, numeric = mp.inf, False
            for path, value in s["closed"]().items():
                if isinstance(value, (str, list)):
                    got = a
                    for p in path:
                        got = got[p]
                    if got != value:
                        raise SystemExit(f"{s['name']}: {path} is {got}, the closed form says {value}")
                    worst = min(worst, mp.mpf(40))
                    continue
                got, numeric = get(a, path), True
                err = abs(got - value) / max(abs(value), mp.mpf(1))
                worst = min(worst, -mp.log10(err) if err > 0 else mp.mpf(40))
            if worst < 25:
                raise SystemExit(f"{s['name']}: the mp100 answer agrees with the closed form to {mp.nstr(worst, 3)} digits only")
            if numeric:
                cross["agrees_to_digits"] = min(int(worst), DIGITS)  # the answer is stored to DIGITS digits
            else:
                cross["agrees"] = "exactly (status and admissible set)"
        out = {"name": s["name"], "version": VERSION, "model": s["model"] + ".json", "params": s["params"], "mode": s["mode"],
               "q": s["q"], "qd": s["qd"], "u": s["u"], "until": s["until"], "hard": s["hard"], "computed_with": f"rbhd simulate --scalar {s['scalar']} --tol {s['tol']}",
               "cross_check": cross, "double_tolerance": s["double_tol"], "check_events": s["check_events"], "answer": a}
        with open(os.path.join(ROOT, "scenarios", s["name"] + ".json"), "w") as f:
            json.dump(out, f, indent=1, ensure_ascii=False)
            f.write("\n")
        print(f"{s['name']}: {a['status']}, {len(a['events'])} events, cross-check {cross}", flush=True)


if __name__ == "__main__":
    main()
