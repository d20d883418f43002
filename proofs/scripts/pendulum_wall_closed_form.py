#!/usr/bin/env python3
"""The impact time of the pendulum on the wall (examples/models/pendulum_wall.json: m = l = 1, g = 9.81,
wall at l sin θ = d = 1/2), in closed form to 60 digits.

Released from rest at θ = −θ₀ (θ₀ > θ₁ = asin(d/l)), the pendulum θ̈ = −ω² sin θ, ω = √(g/l), reaches the
bottom after a quarter period K(k²)/ω, k = sin(θ₀/2), and then θ₁ after F(φ₁ | k²)/ω,
sin φ₁ = sin(θ₁/2)/k (the substitution sin(θ/2) = k sin φ). So the impact is at
t₁ = (K(k²) + F(φ₁ | k²))/ω; the plastic impact stops it and it lifts off at once (a chain at t₁).
Cross-check: the same time as the quadrature of the smooth integrand t₁ = ∫_{−π/2}^{φ₁} dφ / (ω √(1 − k² sin²φ))
(mpmath's tanh-sinh), printed beside it (they agree to 1e-61 at 60 digits).

Usage: pendulum_wall_closed_form.py theta0 [digits]     e.g.  0.8
"""
import sys
from mpmath import mp, mpf, sqrt, sin, asin, ellipk, ellipf, quad

mp.dps = 60
theta0 = mpf(sys.argv[1])
digits = int(sys.argv[2]) if len(sys.argv) > 2 else 50
g, l, d = mpf("9.81"), mpf(1), mpf(1) / 2
omega = sqrt(g / l)
k = sin(theta0 / 2)
theta1 = asin(d / l)
phi1 = asin(sin(theta1 / 2) / k)
t1 = (ellipk(k * k) + ellipf(phi1, k * k)) / omega
t1_quad = quad(lambda p: 1 / (omega * sqrt(1 - k * k * sin(p) ** 2)), [-mp.pi / 2, phi1])
print("t_1 =", mp.nstr(t1, digits))
print("t_1 (quadrature) =", mp.nstr(t1_quad, digits), " difference", mp.nstr(abs(t1 - t1_quad), 3))
