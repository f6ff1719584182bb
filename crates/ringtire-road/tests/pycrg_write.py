"""Writes synthetic OpenCRG files in all four formats with the official writer
(PyPI pycrg 2.2.0): usage pycrg_write.py OUTDIR. Curved, sloped, banked roads with NaN
borders, compact (equidistant v) and explicit v positions, with and without end_xy."""
import math
import sys

try:
    import numpy as np
    import pycrg
except ImportError:
    sys.stderr.write("pycrg and numpy are needed: pip install pycrg==2.2.0 numpy\n")
    sys.exit(3)


def main():
    out = sys.argv[1]
    rng = np.random.default_rng(8608)
    nu, du = 301, 0.05
    u = np.arange(nu) * du
    phi = 0.4 + 0.6 * np.sin(u[1:] / 4.0)  # heading per segment
    slope = 0.02 * np.cos(u / 3.0)
    bank = 0.03 * np.sin(u / 5.0)
    for fmt in ["KRBI", "KDBI", "LRFI", "LDFI"]:
        v = np.linspace(-1.2, 1.4, 27)
        z = 0.01 * rng.standard_normal((nu, v.size))
        z[:40, 0] = np.nan  # NaN at the right border for the first sections
        z[100:130, -3:] = np.nan  # and at the left border further on
        pycrg.write(f"{out}/synthetic_{fmt}.crg", z, du, v, phi, u0=12.0, x0=3.0, y0=-2.0, z0=0.5,
                    slope=slope, banking=bank, fmt=fmt)
        vx = np.array([-1.5, -1.0, -0.2, 0.0, 0.3, 1.1, 1.6])
        zx = 0.02 * rng.standard_normal((nu, vx.size))
        pycrg.write(f"{out}/explicit_v_{fmt}.crg", zx, du, vx, 0.1 * np.ones(nu - 1) + np.linspace(0, 0.8, nu - 1),
                    fmt=fmt, opts={"BORDER_MODE_U": 3, "BORDER_MODE_V": 4})


if __name__ == "__main__":
    main()
