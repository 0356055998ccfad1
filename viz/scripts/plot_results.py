#!/usr/bin/env python3
"""Turn an abrade results directory into PNG figures.

Usage: /usr/bin/python3 viz/scripts/plot_results.py RESULTS_DIR [--out DIR]

Reads RESULTS_DIR/series.csv and summary.json and writes, for the measures the
run has: wear.png (wear volume over time, with the paper's points for WFA and SG),
temperature.png (peak temperature, in a settled scene the contact layer's, and the
200 C isotherm height over time),
beams.png (broken beams and third-body elements over time), contact.png in a
settled scene (the contact patch's radius and the touching elements over time),
and, from results.h5 when the run computed temperatures, profile.png (temperature along the grain axis,
z, at every output step: elements within two mean radii of the axis).
"""
import argparse
import csv
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

# The paper's reference points (MODEL.md section 7).
PAPER = {
    "WFA model, 0.85 ms": (0.85, 2.18e-4),
    "WFA tribometer": (0.85, 2.02e-4),
    "SG model, 0.85 ms": (0.85, 1.04e-4),
    "SG tribometer": (0.85, 1.23e-4),
}


def read_series(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        sys.exit(f"{path}: no rows")
    return {k: [float(r[k]) for r in rows] for k in rows[0]}


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("results")
    ap.add_argument("--out", default=None, help="folder for the PNGs (default: RESULTS/plots)")
    a = ap.parse_args()
    series_path = os.path.join(a.results, "series.csv")
    if not os.path.exists(series_path):
        sys.exit(f"{series_path}: not found (a run without effects writes no series)")
    s = read_series(series_path)
    with open(os.path.join(a.results, "summary.json")) as f:
        summary = json.load(f)
    out = a.out or os.path.join(a.results, "plots")
    os.makedirs(out, exist_ok=True)
    t_ms = [1e3 * t for t in s["time_s"]]
    name = summary.get("case", "")
    written = []

    if "wear_volume_mm3" in s:
        fig, ax = plt.subplots(figsize=(6, 4))
        ax.plot(t_ms, s["wear_volume_mm3"], label=f"abrade: {name}")
        for label, (t, v) in PAPER.items():
            ax.plot([t], [v], "o" if "model" in label else "s", label=f"paper: {label}")
        ax.axvline(0.18, color="grey", lw=0.8, ls=":", label="paper: first wear ~0.18 ms")
        ax.set_xlabel("time [ms]")
        ax.set_ylabel("wear volume [mm$^3$]")
        ax.legend(fontsize=7)
        ax.grid(alpha=0.3)
        written.append(save(fig, out, "wear.png"))

    if "peak_temperature_C" in s:
        fig, ax = plt.subplots(figsize=(6, 4))
        ax.plot(t_ms, s["peak_temperature_C"], color="C3", label="peak temperature")
        if "contact_layer_temperature_C" in s:
            ax.plot(t_ms, s["contact_layer_temperature_C"], color="C1",
                    label="contact layer (mean)")
            ax.legend(fontsize=7, loc="lower right")
        ax.set_xlabel("time [ms]")
        ax.set_ylabel("peak temperature [$^\\circ$C]", color="C3")
        ax2 = ax.twinx()
        ax2.plot(t_ms, s["isotherm_200C_height_um"], color="C0", label="200 C isotherm")
        ax2.set_ylabel("200 $^\\circ$C isotherm height [$\\mu$m]", color="C0")
        ax.grid(alpha=0.3)
        ax.set_title(name)
        written.append(save(fig, out, "temperature.png"))

    if "broken_beams" in s:
        fig, ax = plt.subplots(figsize=(6, 4))
        ax.plot(t_ms, s["broken_beams"], label="broken beams")
        ax.plot(t_ms, s["third_body_count"], label="third-body elements")
        ax.set_xlabel("time [ms]")
        ax.set_ylabel("count")
        ax.legend()
        ax.grid(alpha=0.3)
        written.append(save(fig, out, "beams.png"))

    if "contact_radius_um" in s:
        fig, ax = plt.subplots(figsize=(6, 4))
        ax.plot(t_ms, s["contact_radius_um"], color="C2", label="patch radius sqrt(sum pi R^2 / pi)")
        ax.set_xlabel("time [ms]")
        ax.set_ylabel("contact patch radius [$\\mu$m]", color="C2")
        ax2 = ax.twinx()
        ax2.plot(t_ms, s["touching_elements"], color="C7", lw=0.8, label="touching elements")
        ax2.set_ylabel("touching elements", color="C7")
        ax.grid(alpha=0.3)
        ax.set_title(f"{name}: contact patch")
        written.append(save(fig, out, "contact.png"))

    h5_path = os.path.join(a.results, "results.h5")
    if os.path.exists(h5_path):
        profile = axis_profile(h5_path)
        if profile:
            fig, ax = plt.subplots(figsize=(6, 4))
            cmap = plt.get_cmap("viridis")
            for k, (t, z, temp) in enumerate(profile):
                ax.plot(z, temp, ".-", ms=3, lw=0.8, color=cmap(k / max(1, len(profile) - 1)),
                        label=f"{1e3 * t:.3g} ms")
            ax.set_xlabel("height above the workpiece z [$\\mu$m]")
            ax.set_ylabel("temperature [$^\\circ$C]")
            ax.set_title(f"{name}: along the grain axis")
            ax.legend(fontsize=6, ncol=2)
            ax.grid(alpha=0.3)
            written.append(save(fig, out, "profile.png"))

    for w in written:
        print(w)


def axis_profile(path, max_curves=8):
    """(time, z in um, T in C) per output step for the elements near the z axis,
    binned by height; None when the run has no temperatures."""
    import h5py
    import numpy as np

    with h5py.File(path, "r") as f:
        radius = f["body/radius"][()]
        x0 = f["body/reference_position"][()]
        steps = sorted(f["data"].keys(), key=int)
        if not steps or "temperature" not in f["data"][steps[0]]["elements"]:
            return None
        centre = x0[:, :2].mean(axis=0)
        near = np.hypot(*(x0[:, :2] - centre).T) < 2.0 * radius.mean()
        if near.sum() < 2:
            return None
        z = x0[near, 2]
        order = np.argsort(z)
        pick = steps[:: max(1, len(steps) // max_curves)]
        if pick[-1] != steps[-1]:
            pick.append(steps[-1])
        out = []
        for s in pick:
            g = f["data"][s]
            temp = g["elements/temperature"][()][near] - 273.15
            out.append((g.attrs["time"], 1e6 * z[order], temp[order]))
        return out


def save(fig, out, name):
    path = os.path.join(out, name)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return path


if __name__ == "__main__":
    main()
