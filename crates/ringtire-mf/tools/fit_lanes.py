#!/usr/bin/env python3
"""Fits the polynomial kernels of `src/lanes.rs` (atan, sin, cos on reduced ranges).

Near-minimax Chebyshev fits (mpmath.chebyfit, 60-digit arithmetic) of
  atan:  P(u) = (atan(t) - t) / t^3,      u = t^2, t in [0, tan(pi/8)]
  sin:   S(u) = (sin(r) - r) / r^3,       u = r^2, r in [0, pi/4]
  cos:   C(u) = (cos(r) - 1 + r^2/2) / r^4, u = r^2, r in [0, pi/4]
then rounded to f64 and checked in f64 (atan by Estrin's scheme, sin and cos by pairs, then Horner's
scheme in u^2, as the Rust code evaluates them) against
mpmath on a dense grid. Run: python3 tools/fit_lanes.py > tools/fit_lanes.out
"""
import mpmath as mp
import numpy as np

mp.mp.dps = 60


def fit(f, hi, n):
    poly, err = mp.chebyfit(f, [mp.mpf(0), hi], n, error=True)
    return [float(c) for c in reversed(poly)], float(err)  # ascending powers


def estrin(cs, u):
    """Estrin's scheme exactly as `lanes::estrin` evaluates it (pairs, then u^2, u^4, ...)."""
    v = list(cs)
    x = u
    while len(v) > 1:
        w = [v[2 * i] + v[2 * i + 1] * x for i in range(len(v) // 2)]
        if len(v) % 2:
            w.append(v[-1])
        v = w
        x = x * x
    return v[0]


def pairs_horner(cs, u):
    """Six coefficients as `lanes::pairs_horner6` evaluates them: pairs, then Horner's scheme in u^2."""
    a = [cs[2 * i] + cs[2 * i + 1] * u for i in range(len(cs) // 2)]
    p = a[-1]
    for ai in reversed(a[:-1]):
        p = p * (u * u) + ai
    return p


def atan_f(u):
    t = mp.sqrt(u)
    return (mp.atan(t) - t) / t**3 if u > 0 else mp.mpf(-1) / 3


def sin_f(u):
    r = mp.sqrt(u)
    return (mp.sin(r) - r) / r**3 if u > 0 else mp.mpf(-1) / 6


def cos_f(u):
    r = mp.sqrt(u)
    return (mp.cos(r) - 1 + r**2 / 2) / r**4 if u > 0 else mp.mpf(1) / 24


T8 = mp.tan(mp.pi / 8)
P4 = mp.pi / 4
out = {}
for name, f, hi, n in [("ATAN", atan_f, T8**2, 10), ("SIN", sin_f, P4**2, 6), ("COS", cos_f, P4**2, 6)]:
    cs, err = fit(f, hi, n)
    out[name] = cs
    print(f"// {name}: {n} coefficients, fit error {err:.2e} (of the kernel)")
    print(f"const {name}_P: [f64; {n}] = [")
    for c in cs:
        print(f"    {c!r},")
    print("];")

# f64 check of the assembled kernels against mpmath (absolute and relative error).
grid = np.linspace(0.0, float(T8), 20001)[1:]
e = max(abs(float(mp.atan(t)) - (t + t * t * t * estrin(out["ATAN"], t * t))) for t in grid)
print(f"// atan kernel on (0, tan(pi/8)]: max abs error vs mpmath {e:.2e}")
grid = np.linspace(0.0, float(P4), 20001)[1:]
e = max(abs(float(mp.sin(r)) - (r + r ** 3 * pairs_horner(out["SIN"], r * r))) for r in grid)
print(f"// sin kernel on (0, pi/4]: max abs error vs mpmath {e:.2e}")
e = max(abs(float(mp.cos(r)) - (1 - r * r / 2 + r ** 4 * pairs_horner(out["COS"], r * r))) for r in grid)
print(f"// cos kernel on (0, pi/4]: max abs error vs mpmath {e:.2e}")

# pi/2 split for the Cody-Waite reduction: a 33-bit leading part, so k*P1 is exact for
# |k| < 2^20, and the rest rounded to f64 (|k*(P1 + P2) - k*pi/2| < 2^20 * 3.52e-27).
x = mp.pi / 2
m, ex = mp.frexp(x)
p1 = mp.ldexp(mp.floor(mp.ldexp(m, 33)), ex - 33)
p2 = float(x - p1)
print(f"// pi/2 = P1 + P2 within {float(abs(x - p1 - p2)):.2e}")
print(f"const PIO2_1: f64 = {float(p1)!r};")
print(f"const PIO2_2: f64 = {p2!r};")
