#!/usr/bin/env python3
"""What accuracy costs in time: sweep every knob that trades one for the other.

Usage: /usr/bin/python3 scripts/study.py CASE.toml --out DIR [--small]
                        [--abrade build/coupling/abrade] [--knobs dt,radius,rtol,interval,solver]
                        [--values KNOB=v1,v2,...] [--measures m1,m2,...] [--bodies DIR]
                        [--set key=value ...] [--plot m1,m2,...] [--replot]

From the case's reference setting, one knob at a time:
  dt        run.dt_factor        0.4, 0.2, 0.1 (reference), 0.05
  radius    body.element_radius  6, 4.5, 3, 2.25 um (reference: the case's own)
  rtol      thermal.rtol         1e-2 .. 1e-6 (reference 1e-5)
  interval  coupling.interval    1000, 100, 10 (reference), 1 steps
  solver    thermal.solver       explicit (forward Euler at its limit) against cvode
  fraction  thermal.explicit_fraction  0.9 (reference), 0.45, 0.225 of the explicit limit
  wave      micro.wave_fraction  0.02, 0.01, 0.005, 0.0025, 0.00125 (mass scaling: the
            wave's transit over the contact time; half the fraction, a quarter the density)
--values replaces a knob's values (the last one is the reference of its errors);
--measures the summary.json figures compared (default: wear volume and height, peak
temperature, isotherm); --bodies where the radius knob's packed bodies are kept
(default: beside the case); --set a key for every run (as abrade run --set);
--plot the measures whose largest error the figure draws (default: all of them);
--replot draws DIR/study.png again from DIR/study.csv without running.
For each run: wear volume and height, peak temperature, 200 C isotherm height, wall
time, element-steps per second, peak memory; each measure's error is relative to
the finest setting of that knob (the last value listed; for the solver, explicit
stepping is the reference). Writes DIR/study.csv, DIR/study.md (the table) and
DIR/study.png (largest relative error of the four measures against wall time, one
curve per knob). --small: two values per knob (what CI runs).
"""
import argparse
import csv
import json
import os
import platform
import subprocess
import sys
import time

MEASURES = ["wear_volume_mm3", "wear_height_um", "peak_temperature_C", "isotherm_200C_height_um"]

KNOBS = {
    "dt": ("run.dt_factor", [0.4, 0.2, 0.1, 0.05], 0.1),
    "radius": ("body.element_radius", [6e-6, 4.5e-6, 3e-6, 2.25e-6], None),
    "rtol": ("thermal.rtol", [1e-2, 1e-3, 1e-4, 1e-5, 1e-6], 1e-5),
    "interval": ("coupling.interval", [1000, 100, 10, 1], 10),
    "solver": ("thermal.solver", ["cvode", "explicit"], "cvode"),
    "fraction": ("thermal.explicit_fraction", [0.9, 0.45, 0.225], 0.9),
    "wave": ("micro.wave_fraction", [0.02, 0.01, 0.005, 0.0025, 0.00125], 0.005),
}
SMALL = {"dt": [0.2, 0.1], "radius": [4.5e-6, 3e-6], "rtol": [1e-3, 1e-5],
         "interval": [100, 10], "solver": ["cvode", "explicit"], "fraction": [0.9, 0.45],
         "wave": [0.01, 0.005]}


def number(text):
    try:
        return int(text)
    except ValueError:
        try:
            return float(text)
        except ValueError:
            return text


def run(abrade, case, out, sets):
    args = [abrade, "run", case, "-q", "-o", out]
    for k, v in sets.items():
        args += ["--set", f"{k}={v}"]
    t0 = time.time()
    p = subprocess.run(args, capture_output=True, text=True)
    if p.returncode != 0:
        sys.exit(f"study: {' '.join(args)} failed ({p.returncode}):\n{p.stderr}")
    with open(os.path.join(out, "summary.json")) as f:
        s = json.load(f)
    s["_wall"] = time.time() - t0
    return s


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("case")
    ap.add_argument("--out", required=True)
    ap.add_argument("--abrade", default=os.path.join(os.path.dirname(__file__), "..", "build",
                                                     "coupling", "abrade"))
    ap.add_argument("--small", action="store_true")
    ap.add_argument("--knobs", default="dt,radius,rtol,interval,solver")
    ap.add_argument("--values", action="append", default=[], metavar="KNOB=v1,v2,...")
    ap.add_argument("--measures", default=",".join(MEASURES))
    ap.add_argument("--bodies", help="where the radius knob's bodies are kept")
    ap.add_argument("--set", action="append", default=[], metavar="key=value")
    ap.add_argument("--plot", help="measures the figure's largest error is over")
    ap.add_argument("--replot", action="store_true")
    a = ap.parse_args()
    a.measures = a.measures.split(",")
    drawn = a.plot.split(",") if a.plot else a.measures
    if a.replot:
        with open(os.path.join(a.out, "study.csv")) as f:
            rows = [{k: number(v) for k, v in r.items()} for r in csv.DictReader(f)]
        plot(rows, os.path.join(a.out, "study.png"), a.case, drawn)
        return
    given = {}
    for item in a.values:
        knob, _, vs = item.partition("=")
        if knob not in KNOBS or not vs:
            sys.exit(f"study: --values {item}: expected KNOB=v1,v2,... with KNOB one of "
                     f"{', '.join(KNOBS)}")
        given[knob] = [number(v) for v in vs.split(",")]
    common = {}
    for item in a.set:
        k, _, v = item.partition("=")
        common[k] = v
    os.makedirs(a.out, exist_ok=True)
    if a.bodies:
        os.makedirs(a.bodies, exist_ok=True)
    rows = []
    for knob in a.knobs.split(","):
        if knob not in KNOBS:
            sys.exit(f"study: unknown knob '{knob}' (one of {', '.join(KNOBS)})")
        key, values, _ = KNOBS[knob]
        if a.small:
            values = SMALL[knob]
        values = given.get(knob, values)
        results = []
        for v in values:
            sets = dict(common)
            sets[key] = v
            if knob == "radius":  # one cached body per radius (beside the case by default)
                name = f"study_body_{v * 1e6:g}um.h5"
                sets["body.file"] = os.path.abspath(os.path.join(a.bodies, name)) if a.bodies else name
            label = f"{knob}={v:g}" if not isinstance(v, str) else f"{knob}={v}"
            print(f"study: {label}", flush=True)
            s = run(a.abrade, a.case, os.path.join(a.out, "runs", label), sets)
            results.append((v, s))
        fine = results[-1][1]
        for v, s in results:
            row = {"knob": knob, "key": key, "value": v, "n_elements": s["n_elements"],
                   "steps": s["steps"], "wall_s": round(s["wall_s"], 3),
                   "element_steps_per_s": round(s.get("element_steps_per_s", 0.0)),
                   "peak_rss_MB": round(s.get("peak_rss_MB", 0.0), 1),
                   "thermal_steps": s.get(s.get("thermal_solver", "cvode"), {}).get("steps", "")}
            worst = 0.0
            for m in a.measures:
                x, ref = s.get(m, 0.0), fine.get(m, 0.0)
                err = abs(x - ref) / abs(ref) if ref else (0.0 if x == ref else 1.0)
                row[m] = x
                row[m.rsplit("_", 1)[0] + "_error"] = round(err, 5)
                worst = max(worst, err)
            row["max_error"] = round(worst, 5)
            rows.append(row)
    with open(os.path.join(a.out, "study.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
        w.writeheader()
        w.writerows(rows)
    write_table(rows, a)
    plot(rows, os.path.join(a.out, "study.png"), a.case, drawn)
    print(os.path.join(a.out, "study.csv"))


LABELS = {"wear_volume_mm3": ("wear [mm3]", ".4g"), "wear_height_um": ("height [um]", ".2f"),
          "peak_temperature_C": ("peak [C]", ".0f"),
          "isotherm_200C_height_um": ("isotherm [um]", ".1f"),
          "contact_layer_mean_temperature_C": ("contact layer mean [C]", ".2f"),
          "contact_layer_peak_temperature_C": ("contact layer peak [C]", ".1f"),
          "peak_grain_temperature_C": ("hottest intact [C]", ".0f")}


def write_table(rows, a):
    machine = f"{platform.processor() or platform.machine()}, {os.cpu_count()} cores"
    with open(os.path.join(a.out, "study.md"), "w") as f:
        f.write(f"Case `{os.path.relpath(a.case)}`, {time.strftime('%Y-%m-%d')}, {machine}.\n\n")
        heads = "".join(f" {LABELS.get(m, (m, ''))[0]} | err |" for m in a.measures)
        f.write("| knob | value | elements | steps | wall [s] | element-steps/s | memory [MB] |"
                + heads + "\n")
        f.write("|---" * (7 + 2 * len(a.measures)) + "|\n")
        for r in rows:
            f.write(f"| {r['knob']} | {r['value']} | {r['n_elements']} | {r['steps']} | "
                    f"{r['wall_s']:.1f} | {r['element_steps_per_s']:.3g} | {r['peak_rss_MB']} |")
            for m in a.measures:
                fmt = LABELS.get(m, (m, ".4g"))[1]
                f.write(f" {r[m]:{fmt}} | {100 * r[m.rsplit('_', 1)[0] + '_error']:.1f} % |")
            f.write("\n")


def plot(rows, path, case, measures):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(6.5, 4.5))
    for knob in dict.fromkeys(r["knob"] for r in rows):
        pts = [r for r in rows if r["knob"] == knob]
        xs = [r["wall_s"] for r in pts]
        # the finest point has error 0
        ys = [max(max(r[m.rsplit("_", 1)[0] + "_error"] for m in measures), 1e-5) for r in pts]
        ax.plot(xs, ys, "o-", label=f"{knob} ({pts[0]['key']})")
        for r, x, y in zip(pts, xs, ys):
            ax.annotate(f"{r['value']:g}" if not isinstance(r["value"], str) else r["value"],
                        (x, y), fontsize=6, xytext=(3, 3), textcoords="offset points")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("wall time [s]")
    names = ", ".join(LABELS.get(m, (m,))[0].split(" [")[0] for m in measures)
    ax.set_ylabel(f"largest relative error ({names})", fontsize=8)
    ax.set_title(f"accuracy against time: {os.path.basename(case)}", fontsize=9)
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=120)


if __name__ == "__main__":
    main()
