#!/usr/bin/python3
"""Thermal against mechanical share of the stress at a run's first breaks.

usage: scripts/first_breaks.py RUN_WITH_EXPANSION RUN_WITHOUT [WINDOWS]

Both runs are the same case, one with effect thermal_expansion and one without
(same body, loads and heat), each with results.h5 and a criterion other than von
Mises (the beams' equivalent_stress is written). Until the first beam breaks the
two differ only by the rest lengths' thermal strain, so by linear superposition
the stress without expansion is the mechanical share and the rest the thermal
one. For the beams that break in the first WINDOWS output intervals (default 1)
of the run with expansion, the equivalent stress of both runs at the output
before those breaks is compared, where neither run has broken them yet.
"""
import sys

import h5py
import numpy as np


def steps(f):
    return sorted(f["data"].keys(), key=int)


def main():
    on_dir, off_dir = sys.argv[1], sys.argv[2]
    windows = int(sys.argv[3]) if len(sys.argv) > 3 else 1
    on = h5py.File(on_dir + "/results.h5", "r")
    off = h5py.File(off_dir + "/results.h5", "r")
    s_on, s_off = steps(on), steps(off)
    broken = [np.asarray(on["data"][k]["beams"]["broken"][:]).astype(bool) for k in s_on]
    first = next(i for i, b in enumerate(broken) if b.any())
    if first == 0:
        sys.exit("beams broke before the first output: no earlier state to compare")
    before = s_on[first - 1]
    if before not in off["data"]:
        sys.exit(f"step {before} is not in the run without expansion")
    last = min(first + windows - 1, len(broken) - 1)
    new = broken[last] & ~broken[first - 1]
    off_broken = np.asarray(off["data"][before]["beams"]["broken"][:]).astype(bool)
    eq_on = np.asarray(on["data"][before]["beams"]["equivalent_stress"][:])
    eq_off = np.asarray(off["data"][before]["beams"]["equivalent_stress"][:])
    sel = new & ~off_broken
    t = on["data"][before].attrs.get("time", None)
    t_last = on["data"][s_on[last]].attrs.get("time", None)
    x0 = np.asarray(on["body"]["reference_position"][:])
    ends = np.asarray(on["body"]["beam_ends"][:])
    z = 0.5 * (x0[ends[sel, 0], 2] + x0[ends[sel, 1], 2]) - x0[:, 2].min()
    temp = np.asarray(on["data"][before]["elements"]["temperature"][:]) - 273.15
    tb = 0.5 * (temp[ends[sel, 0]] + temp[ends[sel, 1]])
    a, b = eq_on[sel], eq_off[sel]
    share = 1.0 - b / a
    print(f"first breaks: {int(new.sum())} beams by output {s_on[last]} "
          f"(t = {t_last}); compared at output {before} (t = {t}), "
          f"{int(sel.sum())} of them intact in both runs")
    print(f"equivalent stress with expansion: median {np.median(a) / 1e6:.1f} MPa; "
          f"without: {np.median(b) / 1e6:.1f} MPa")
    print(f"thermal share 1 - without / with: median {np.median(share):.3f}, "
          f"quartiles {np.percentile(share, 25):.3f} / {np.percentile(share, 75):.3f}; "
          f"of the summed stress {1 - b.sum() / a.sum():.3f}")
    print(f"where: height above the tip median {np.median(z) * 1e6:.1f} um "
          f"(quartiles {np.percentile(z, 25) * 1e6:.1f} / {np.percentile(z, 75) * 1e6:.1f}); "
          f"beam temperature median {np.median(tb):.0f} C")


if __name__ == "__main__":
    main()
