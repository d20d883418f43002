#!/usr/bin/env python3
"""Relative event-time errors of `rbhd simulate` in double at the default tolerance, on the scenes of the
table of docs/accuracy.md §2, "Event times at the default tolerance" (proofs/simulate_method.md (h)).

References: the 60-digit ones of the tests (tests/test_simulate_models.cpp, from rocking_quadrature.py,
pendulum_wall_closed_form.py, bar_quadrature.py); the chapter's §A exactly (1/√5, 1, 11/10, 161/10); the
grazing root t₋ = (v − √(v² − 10))/10 in mpmath at 50 digits from the double v of the start.

Usage: event_time_errors.py RBHD MODELS_DIR [OPTION…]   e.g.  build-rel/rbhd examples/models [--no-refine]
(the options are passed to every `rbhd simulate`)
"""
import json, math, subprocess, sys
from fractions import Fraction as F
from decimal import Decimal
rbhd, models, extra = sys.argv[1], sys.argv[2], sys.argv[3:]
def run(model, mode, q, qd, until, u=None, params=()):
    cmd = [rbhd, 'simulate', f'{models}/{model}', '--mode', *mode, '--q', ','.join(repr(x) for x in q),
           '--qd', ','.join(repr(x) for x in qd), '--until', str(until), '--json', *extra]
    if u is not None: cmd += ['--u', u]
    for p in params: cmd += ['--param', p]
    a = json.loads(subprocess.run(cmd, capture_output=True, text=True, check=True).stdout.splitlines()[-1])
    return [e['t'] for e in a['events']], a['status']
def errs(ts, refs):
    return [float(abs(F(t) - F(Decimal(r))) / F(Decimal(r))) for t, r in zip(ts, refs)]
block = ["0.2863055496181893606793236355221188497812390780133936534","0.6552270496432814177978067769327138954478528245048725337",
"0.9047600574018229508906303829022453576711677371367156669","1.0767219536691614223360067522024212336448602411042604913",
"1.1962061919981414803875161183618446183494056158478234954","1.2795466640292700382063721290080431164582902915411741078",
"1.3377836659248673492526627067099327879314328924068384997","1.3785149864441241889566790747027636672237894517467854695",
"1.4070150787820784711781224164813483129488801030513861889","1.4269610899237625912142541308876122699619969312726273882",
"1.4409219081946961608182592167424952446522594468241303029","1.4506940045139527139255043231644900950384470567628040317"]
slender = ["0.97631505019770924899499954429249296128688371238281","2.17108396232492463599954077196641019468968836349607",
"3.11624663457805073493283459505276275766117069964757","3.90846593660638051449185792912506261452643586623803",
"4.59074886935121344530260230526496428267378567559083","5.18769960823493993132414118500645623554045725633321",
"5.71537105568041683984222680979134917427032990467649","6.18513223310622757633656913450515095744954482564506",
"6.60550052281505288387478842937687348109672461061689","6.98312261455027869404874195551966994380425622476621",
"7.32334729382226299185281141072470957691939420635030","7.63058244202855499118763862959587700618211362787881"]
def rock(w, h, th, until, refs, name):
    ts, st = run('rocking_block.json', ['L', 'Lt'], [0.0, float(F(w)) * math.sin(th) + float(F(h)) * math.cos(th), th], [0.0, 0.0, 0.0], until, params=[f'w={w}', f'h={h}'])
    e = errs(ts, refs); print(f'{name}: {st}, {len(ts)} events; errors', ' '.join(f'{x:.1e}' for x in e), f'; max {max(e):.2g}')
rock('1/2', '1', 0.1, 1.46, block, 'rocking block (1/2, 1, 0.1)')
rock('3/10', '6/5', 0.2, 4.0, slender, 'slender block (0.3, 1.2, 0.2) until 4')
rock('3/10', '6/5', 0.2, 7.7, slender, 'slender block until 7.7')
t1 = "0.757337454424024967059181969862115327079213892704448309"
for until in (0.8, 2):
    ts, st = run('pendulum_wall.json', ['{}'], [-0.8], [0.0], until, u='0')
    print(f'pendulum on the wall until {until}: {st}; errors', ' '.join(f'{x:.2e}' for x in errs(ts[:2], [t1, t1])))
ts, st = run('bar.json', ['{}'], [0.0, 0.35, math.pi / 6], [0.0, 0.0, 0.0], 1)
print('tilted bar: ', st, 'errors', ' '.join(f'{x:.2e}' for x in errs(ts, ["0.14278431229270644669672801877508532804585338605913", "0.3025013388293158169655884200417873914898868196166"])))
ts, st = run('chapter.json', ['{}'], [0.0, 0.0], [1.0, 0.0], 20, u='0,-10')
ex = [None, 1, F(11, 10), F(161, 10)]
print('chapter §A:', st, ts, 'errors t2..t4', ' '.join(f'{float(abs(F(t) - r) / r):.2e}' for t, r in zip(ts[1:], ex[1:])),
      f'; t1 vs 1/sqrt(5) {abs(ts[0] - 1 / math.sqrt(5)) / (1 / math.sqrt(5)):.1e}')

from mpmath import mp, mpf, sqrt as msqrt
mp.dps = 50
for eps in ('1e-6', '1e-9'):
    vy = math.sqrt(20 * (0.5 + float(eps)))
    ts, st = run('chapter.json', ['{}'], [0.0, 0.5], [0.0, vy], 0.5, u='0,-10')
    ref = (mpf(vy) - msqrt(mpf(vy) ** 2 - 10)) / 10
    print(f'grazing eps {eps}:', st, f'{float(abs(mpf(ts[0]) - ref) / ref):.2e}')
