#!/usr/bin/env python3
"""Plot the same measures of several runs over time, one curve per run.

Usage: /usr/bin/python3 viz/scripts/compare_runs.py DIR [DIR ...] --out F.png
           [--columns wear_volume_mm3,isotherm_200C_height_um] [--labels a,b,...]

Reads each DIR/series.csv; one panel per column (a run without that column, e.g.
the isotherm of a two-zone run, is left out of that panel).
"""
import argparse
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("runs", nargs="+")
    ap.add_argument("--out", required=True)
    ap.add_argument("--columns", default="wear_volume_mm3,isotherm_200C_height_um")
    ap.add_argument("--labels", default=None)
    a = ap.parse_args()
    columns = a.columns.split(",")
    labels = a.labels.split(",") if a.labels else [os.path.basename(r.rstrip("/")) for r in a.runs]
    if len(labels) != len(a.runs):
        sys.exit("compare_runs: one label per run")
    fig, axes = plt.subplots(1, len(columns), figsize=(5 * len(columns), 3.8), squeeze=False)
    for run, label in zip(a.runs, labels):
        with open(os.path.join(run, "series.csv"), newline="") as f:
            rows = list(csv.DictReader(f))
        t = [1e3 * float(r["time_s"]) for r in rows]
        for ax, col in zip(axes[0], columns):
            if rows and col in rows[0]:
                ax.plot(t, [float(r[col]) for r in rows], label=label)
    for ax, col in zip(axes[0], columns):
        ax.set_xlabel("time [ms]")
        ax.set_ylabel(col)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(a.out, dpi=120)
    print(a.out)


if __name__ == "__main__":
    main()
