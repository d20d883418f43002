#!/usr/bin/env python3
"""Impact times and accumulation time t∞ of a plastic rocking block, by quadrature (60 digits).

The block (half-width w, half-height h, uniform, M = diag(m, m, m(w²+h²)/3), gravity g) is released at
rest on corner L at tilt θ₀ > 0 and rocks on its bottom corners (proofs/simulate_bodies.md J1–J4):
d = √(w²+h²), tan α = w/h, k = 3g/(4d), Housner's ratio ρ = 1 − (3/2) sin²α. The first fall takes
t₁ = ∫_{α−θ₀}^{α} dψ / √(2k(cos(α−θ₀) − cos ψ)); after impact n the speed is Ωₙ = ρⁿ ω,
ω² = 2k(cos(α−θ₀) − cos α), and the flight back to θ = 0 takes
T(Ω) = 2 ∫_{ψ*}^{α} dψ / √(Ω² − 2k(cos ψ − cos α)),  cos ψ* = cos α + Ω²/(2k).
t∞ = t₁ + Σₙ T(Ωₙ); the tail beyond Ωₙ < 1e-30 ω is bounded by T(Ω) ≤ 2Ω/(k sin α)·(1 + O(Ω²)).

Usage: rocking_quadrature.py w h theta0 [g] [working digits, default 100]   e.g.  0.5 1 0.1   or   0.3 1.2 0.2
The times are printed to 60 digits; at 100 working digits they agree with 120 to 57 (0.5 1 0.1).
"""
import sys
from mpmath import mp, mpf, sqrt, cos, sin, atan, acos, quad

mp.dps = int(sys.argv[5]) if len(sys.argv) > 5 else 100  # 60 digits: the 1/√ endpoints cost ~15 of them
w, h, theta0 = (mpf(x) for x in sys.argv[1:4])
g = mpf(sys.argv[4]) if len(sys.argv) > 4 else mpf("9.81")
d = sqrt(w * w + h * h)
alpha = atan(w / h)
k = 3 * g / (4 * d)
rho = 1 - mpf(3) / 2 * sin(alpha) ** 2
psi0 = alpha - theta0
t1 = quad(lambda p: 1 / sqrt(2 * k * (cos(psi0) - cos(p))), [psi0, alpha]).real
omega = sqrt(2 * k * (cos(psi0) - cos(alpha)))


def flight(Om):
    psi_star = acos(cos(alpha) + Om * Om / (2 * k))
    return 2 * quad(lambda p: 1 / sqrt(Om * Om - 2 * k * (cos(p) - cos(alpha))), [psi_star, alpha]).real


t, Om, times = t1, omega, [t1]
while Om > omega * mpf("1e-30"):
    Om *= rho
    t += flight(Om)
    times.append(t)
tail = 2 * Om / (k * sin(alpha)) * rho / (1 - rho) * (1 + Om)  # the remaining flights, bounded
print("rho =", mp.nstr(rho, 20))
for n, tn in enumerate(times[:12], 1):
    print(f"t_{n} =", mp.nstr(tn, 60))
print("t_inf =", mp.nstr(t, 25), " (+ tail <", mp.nstr(tail, 3), ")")
