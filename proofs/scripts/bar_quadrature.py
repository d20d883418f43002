#!/usr/bin/env python3
"""Event times of the tilted frictionless bar (examples/models/bar.json: m = 1, l = 1/2, g = 9.81), by
quadrature to 60 digits.

Released from rest at tilt θ₀ with its lower end `left` a height y₀ above the floor, the bar falls
freely until t₁ = √(2 y₀/g), hits with (0, −v, 0), v = g t₁, and the impulsive reset into {left}
(proofs/simulate_bodies.md G) gives θ̇⁺ = −3 c v / (l (1 + 3c²)), c = cos θ₀. On {left} (frictionless,
x constant, y = l sin θ) the energy E = ½ (m l² cos²θ + I) θ̇² + m g l sin θ, I = m l²/3, is conserved,
so θ reaches 0 (the right end lands: the second, simultaneous-free impact) at
t₂ = t₁ + ∫₀^{θ₀} dθ / √(2 (E − m g l sin θ) / (m l² cos²θ + I)).

Usage: bar_quadrature.py theta0 y0     e.g.  "pi/6" 0.1
"""
import sys
from mpmath import mp, mpf, sqrt, sin, cos, pi, quad

mp.dps = 60
theta0 = eval(sys.argv[1], {"pi": pi, "mpf": mpf}) if "pi" in sys.argv[1] else mpf(sys.argv[1])
y0 = mpf(sys.argv[2])
m, l, g = mpf(1), mpf(1) / 2, mpf("9.81")
I = m * l * l / 3
t1 = sqrt(2 * y0 / g)
v = g * t1
c = cos(theta0)
w = -3 * c * v / (l * (1 + 3 * c * c))
E = (m * l * l * c * c + I) * w * w / 2 + m * g * l * sin(theta0)
t2 = t1 + quad(lambda th: 1 / sqrt(2 * (E - m * g * l * sin(th)) / (m * l * l * cos(th) ** 2 + I)), [0, theta0])
print("t_1 =", mp.nstr(t1, 50))
print("t_2 =", mp.nstr(t2, 50))
