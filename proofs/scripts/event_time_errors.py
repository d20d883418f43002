#!/usr/bin/env python3
"""Relative event-time errors of `rbhd simulate` in double at the default tolerance, on the scenes of the
README's table "Event times at the default tolerance" (proofs/simulate_method.md (h)).

References: the 60-digit ones of the tests (tests/test_simulate_models.cpp, from rocking_quadrature.py,
pendulum_wall_closed_form.py, bar_quadrature.py); the chapter's §A exactly (1/√5, 1, 11/10, 161/10); the
grazing root t₋ = (v − √(v² − 10))/10 in mpmath at 50 digits from the double v of the start.

Usage: event_time_errors.py RBHD MODELS_DIR     e.g.  build-rel/rbhd examples/models
"""
import json, math, subprocess, sys
from fractions import Fraction as F
from decimal import Decimal
rbhd, models = sys.argv[1], sys.argv[2]
def run(model, mode, q, qd, until, u=None, params=()):
    cmd = [rbhd, 'simulate', f'{models}/{model}', '--mode', *mode, '--q', ','.join(repr(x) for x in q),
           '--qd', ','.join(repr(x) for x in qd), '--until', str(until), '--json']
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
slender = ["0.9763150501977092489949995442924929612868834166321","2.1710839623249246359995407719664101946896719827819",
"3.1162466345780507349328345950527627576609349810655","3.908465936606380514491857929125062614526104690862",
"4.5907488693512134453026023052649642826733429545111","5.1876996082349399313241411850064562355398807302603",
"5.7153710556804168398422268097913491742696170091727","6.1851322331062275763365691345051509574488323860629",
"6.6055005228150528838747884293768734810958504274333","6.983122614550278694048741955519669943803244164866",
"7.32334729382226299185281141072470957691836712951","7.6305824420285549911876386295958770061810190772155"]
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
