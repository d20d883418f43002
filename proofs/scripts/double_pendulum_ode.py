#!/usr/bin/env python3
"""The first impact time of the double pendulum's tip on the wall (examples/models/double_pendulum_wall.json:
m1 = m2 = 1, l1 = l2 = 1, g = 9.81, wall x = d = 6/5), by mpmath's Taylor-series integrator to `digits`.

Absolute angles θ1, θ2 from the downward vertical, point masses on massless links. In free flight
(mode {}) the equations of motion M(θ) θ̈ = f(θ, θ̇) are

    (m1 + m2) l1² θ̈1 + m2 l1 l2 cos(θ1 − θ2) θ̈2 = −m2 l1 l2 sin(θ1 − θ2) θ̇2² − (m1 + m2) g l1 sin θ1
    m2 l1 l2 cos(θ1 − θ2) θ̈1 + m2 l2² θ̈2     =  m2 l1 l2 sin(θ1 − θ2) θ̇1² − m2 g l2 sin θ2

(the model file's mass matrix and potential; the Coriolis terms are those of M(θ)). The tip reaches the
wall where a(θ) = d − l1 sin θ1 − l2 sin θ2 = 0: the first sign change of a on a grid of `n` points in
[0, T], then the root by Anderson's method on the integrated solution.

Usage: double_pendulum_ode.py q0 qd0 T n digits [double]    e.g.  -0.6,-1.0 0,0 1.2 24 66 double
With `double`, the start is the decimals rounded to the nearest double (the start of a `double` run,
whose t_1 differs from the exact decimals' by about 1e-16 relative); without, the exact decimals.
Prints t_1 and q(t_1), qd(t_1⁻).
"""
import sys
from mpmath import mp, mpf, sin, cos, odefun, findroot, matrix, lu_solve

mp.dps = int(sys.argv[5])
start = (lambda x: mpf(float(x))) if sys.argv[6:] == ["double"] else mpf
q0 = [start(x) for x in sys.argv[1].split(",")]
qd0 = [start(x) for x in sys.argv[2].split(",")]
T, n = mpf(sys.argv[3]), int(sys.argv[4])
m1 = m2 = l1 = l2 = mpf(1)
g, d = mpf("9.81"), mpf(6) / 5


def rhs(t, y):
    th1, th2, w1, w2 = y
    c, s = cos(th1 - th2), sin(th1 - th2)
    M = matrix([[(m1 + m2) * l1**2, m2 * l1 * l2 * c], [m2 * l1 * l2 * c, m2 * l2**2]])
    f = matrix([-m2 * l1 * l2 * s * w2**2 - (m1 + m2) * g * l1 * sin(th1), m2 * l1 * l2 * s * w1**2 - m2 * g * l2 * sin(th2)])
    a = lu_solve(M, f)
    return [w1, w2, a[0], a[1]]


F = odefun(rhs, 0, q0 + qd0)
gap = lambda t: d - l1 * sin(F(t)[0]) - l2 * sin(F(t)[1])
before = mpf(0)
for k in range(1, n + 1):
    t = T * k / n
    if gap(t) < 0:
        t1 = findroot(gap, (before, t), solver="anderson")
        print("t_1 =", mp.nstr(t1, mp.dps - 6))
        print("q, qd =", [mp.nstr(x, 30) for x in F(t1)])
        break
    before = t
else:
    print("no impact in [0, %s]" % T)
