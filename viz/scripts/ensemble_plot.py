#!/usr/bin/env python3
"""One measure of ensembles over packings (scripts/ensemble.py's ensemble.json), packing by packing.

Usage: /usr/bin/python3 viz/scripts/ensemble_plot.py ENSEMBLE.json[=LABEL] [...] --out F.png
           [--measure wear_volume_mm3] [--ref CASE=VALUE ...] [--log]

Each case of each ensemble is a series: one point per packing (body.seed) and its
mean with the standard error as a band. --ref draws a measured value (a tribometer's
wear, say) for the cases whose name contains CASE; --log puts the measure on a
logarithmic axis, since near a threshold packings spread over decades.
"""
import argparse
import json
import math
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def series_of(path):
    with open(path) as f:
        e = json.load(f)
    for name, case in e["cases"].items():
        runs = case["runs"]
        # Older files left the seed out: the runs are in the order of the seeds.
        seeds = [r.get("seed", s) for r, s in zip(runs, e["seeds"])]
        yield name, seeds, runs, case["summary"]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("ensembles", nargs="+", help="ensemble.json, optionally =LABEL")
    ap.add_argument("--out", required=True)
    ap.add_argument("--measure", default="wear_volume_mm3")
    ap.add_argument("--ref", action="append", default=[], help="CASE=VALUE")
    ap.add_argument("--log", action="store_true")
    a = ap.parse_args()
    refs = []
    for r in a.ref:
        name, _, value = r.partition("=")
        refs.append((name, float(value)))

    fig, ax = plt.subplots(figsize=(8, 5.5))
    entries = []
    for item in a.ensembles:
        path, _, label = item.partition("=")
        for name, seeds, runs, summary in series_of(path):
            entries.append((f"{name} ({label})" if label else name, name, seeds, runs, summary))
    if not entries:
        sys.exit("ensemble_plot: no cases in the files given")
    width = 0.6 / len(entries)
    for k, (label, name, seeds, runs, summary) in enumerate(entries):
        pairs = [(s, r.get(a.measure)) for s, r in zip(seeds, runs)]
        pairs = [(s, v) for s, v in pairs if v is not None and math.isfinite(v)]
        if not pairs:
            sys.exit(f"ensemble_plot: no finite '{a.measure}' in {label}")
        xs = [s - 0.3 + width * (k + 0.5) for s, _ in pairs]
        vs = [v for _, v in pairs]
        # The ensemble's own figures (scripts/ensemble.py), not computed again here.
        mean = summary[a.measure]["mean"]
        se = summary[a.measure]["standard error"]
        se = se if math.isfinite(se) else 0.0 # one packing
        line = ax.plot(xs, vs, "o", label=f"{label}: {mean:.3g} +- {se:.2g}")[0]
        lo, hi = min(s for s, _ in pairs) - 0.4, max(s for s, _ in pairs) + 0.4
        ax.hlines(mean, lo, hi, colors=line.get_color(), linewidth=1)
        ax.fill_between([lo, hi], mean - se, mean + se, color=line.get_color(), alpha=0.15)
        for ref_name, value in refs:
            if ref_name in name:
                ax.hlines(value, lo, hi, colors=line.get_color(), linestyles="dashed",
                          linewidth=1)
    if a.log:
        ax.set_yscale("log")
    ax.set_xlabel("packing (body.seed)")
    ax.set_ylabel(a.measure)
    ax.set_title("mean +- standard error over packings" +
                 ("; dashed: measured" if refs else ""))
    # Below the axes: packings spread over the whole height near a threshold.
    ax.legend(fontsize=8, loc="upper center", bbox_to_anchor=(0.5, -0.13), ncol=2)
    fig.tight_layout()
    fig.savefig(a.out, dpi=120)
    print(f"ensemble_plot: {len(entries)} series to {a.out}")


if __name__ == "__main__":
    main()
