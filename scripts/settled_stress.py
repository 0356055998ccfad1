#!/usr/bin/python3
"""The settled grain's stress field, read from a run's first frame.

usage: scripts/settled_stress.py RUN LOAD_N [HEIGHT_LO HEIGHT_HI]

RUN holds results.h5 written with the element_stress criterion (each element's
virial stress). Prints, by height above the grain's lowest element, the mean and
95th percentile of the largest principal stress (tension positive), then, for the
elements between HEIGHT_LO and HEIGHT_HI um (default 30 36), sigma_zz by distance
from the axis through the lowest element against Boussinesq's traction of a point
force LOAD_N at the tip, 3 F z^3 / (2 pi rho^5) (docs/validation.md, "The loaded
cut's traction").
"""
import sys

import h5py
import numpy as np


def main():
    run, load = sys.argv[1], float(sys.argv[2])
    lo_h, hi_h = (float(sys.argv[3]), float(sys.argv[4])) if len(sys.argv) > 4 else (30.0, 36.0)
    f = h5py.File(run + "/results.h5", "r")
    first = f["data"][sorted(f["data"].keys(), key=int)[0]]
    x = first["elements/position"][:]
    s = first["elements/element_stress"][:]  # xx yy zz yz xz xy
    tensor = np.empty((len(s), 3, 3))
    for a, b, k in [(0, 0, 0), (1, 1, 1), (2, 2, 2), (1, 2, 3), (0, 2, 4), (0, 1, 5)]:
        tensor[:, a, b] = tensor[:, b, a] = s[:, k]
    s1 = np.linalg.eigvalsh(tensor)[:, 2] / 1e6
    tip = np.argmin(x[:, 2])
    z = (x[:, 2] - x[tip, 2]) * 1e6
    r = np.hypot(x[:, 0] - x[tip, 0], x[:, 1] - x[tip, 1]) * 1e6
    print("height [um]  elements  sigma_1 mean / p95 [MPa]")
    for a in range(0, int(z.max()) + 6, 6):
        m = (z >= a) & (z < a + 6)
        if m.any():
            print("%5d-%-5d %6d  %8.1f / %.1f" % (a, a + 6, m.sum(), s1[m].mean(),
                                                 np.percentile(s1[m], 95)))
    h = 0.5 * (lo_h + hi_h) * 1e-6
    band = (z >= lo_h) & (z < hi_h)
    print("\n%g-%g um: radius [um]  elements  sigma_zz [MPa]  Boussinesq [MPa]" % (lo_h, hi_h))
    for a in range(0, int(r[band].max()) + 10, 10):
        m = band & (r >= a) & (r < a + 10)
        if m.any():
            rho = np.hypot((a + 5) * 1e-6, h)
            closed = -3 * load * h**3 / (2 * np.pi * rho**5) / 1e6
            print("%5d-%-5d %6d  %10.1f  %10.1f" % (a, a + 10, m.sum(), s[m, 2].mean() / 1e6, closed))


if __name__ == "__main__":
    main()
