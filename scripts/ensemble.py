#!/usr/bin/env python3
"""A case over packings: the wear's mean and scatter, and what one run cannot tell.

Usage: /usr/bin/python3 scripts/ensemble.py CASE.toml [CASE2.toml ...] --out DIR
           [--seeds 1,2,3] [--set key=value ...] [-j 2] [--reuse]
           [--abrade build/coupling/abrade]

Runs every case once per packing (body.seed; each packing's body file is written to
DIR/bodies/, so no shipped body file is touched), -j runs at once, each on one
OpenMP thread, with output.vtk off. Near a strength where a grain starts to wear,
one run's wear hangs on which beams break first, so a prediction is the mean over
packings with its standard error. Prints, and writes to DIR/ensemble.md and
DIR/ensemble.json, per case: each run's figures, their mean, standard deviation
and standard error of the mean; with two cases, the ratio of the second's mean
wear to the first's, with its error propagated. --reuse takes the runs DIR already
holds completed (to resume an ensemble or add seeds to it).
"""
import argparse
import concurrent.futures
import json
import math
import os
import statistics
import subprocess
import sys
import time

MEASURES = ["wear_volume_mm3", "wear_height_um", "third_body_from_the_contact_share",
            "peak_grain_temperature_C", "contact_layer_mean_temperature_C",
            "grain_internal_kinetic_to_elastic_max", "thermal_energy_balance_error"]


def run_one(abrade, case, out, seed, bodies, sets, reuse):
    summary = os.path.join(out, "summary.json")
    if reuse and os.path.exists(summary):
        with open(summary) as f:
            s = json.load(f)
        if s.get("status") == "completed":
            s["_wall"] = s.get("wall_s", float("nan"))
            return s
    name = os.path.splitext(os.path.basename(case))[0]
    body = os.path.abspath(os.path.join(bodies, f"{name}_seed{seed}.h5"))
    args = [abrade, "run", case, "-q", "-o", out, "--set", "output.vtk=false",
            "--set", f"body.seed={seed}", "--set", f"body.file={body}"]
    for s in sets:
        args += ["--set", s]
    env = dict(os.environ, OMP_NUM_THREADS="1")
    t0 = time.time()
    p = subprocess.run(args, capture_output=True, text=True, env=env)
    if p.returncode != 0: # said at once; the others go on and the summary leaves it out
        print(f"ensemble: {' '.join(args)} failed ({p.returncode}):\n{p.stderr}",
              file=sys.stderr, flush=True)
        return None
    with open(summary) as f:
        s = json.load(f)
    s["_wall"] = time.time() - t0
    return s


def stats(values):
    # A measure a scene does not make (summary.json leaves it out) is NaN, and so are
    # its figures; statistics.stdev cannot take a NaN.
    values = [v for v in values if v is not None and math.isfinite(v)]
    if not values:
        return float("nan"), float("nan"), float("nan")
    m = statistics.fmean(values)
    sd = statistics.stdev(values) if len(values) > 1 else float("nan")
    return m, sd, sd / math.sqrt(len(values))


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("cases", nargs="+")
    ap.add_argument("--out", required=True)
    ap.add_argument("--seeds", default="1,2,3")
    ap.add_argument("--set", action="append", default=[], dest="sets")
    ap.add_argument("-j", type=int, default=2)
    ap.add_argument("--reuse", action="store_true",
                    help="take a run whose summary.json says completed instead of running it")
    ap.add_argument("--abrade", default=os.path.join(os.path.dirname(__file__), "..", "build",
                                                     "coupling", "abrade"))
    a = ap.parse_args()
    seeds = [int(s) for s in a.seeds.split(",")]
    bodies = os.path.join(a.out, "bodies")
    os.makedirs(bodies, exist_ok=True)
    jobs = {}
    with concurrent.futures.ThreadPoolExecutor(max_workers=a.j) as pool:
        for case in a.cases:
            name = os.path.splitext(os.path.basename(case))[0]
            for seed in seeds:
                out = os.path.join(a.out, f"{name}_seed{seed}")
                jobs[(name, seed)] = pool.submit(run_one, a.abrade, case, out, seed, bodies,
                                                 a.sets, a.reuse)
    names = [os.path.splitext(os.path.basename(c))[0] for c in a.cases]
    result = {"seeds": seeds, "sets": a.sets, "cases": {}}
    lines = [f"Seeds {a.seeds}; --set {' '.join(a.sets) or '(none)'}", ""]
    failed = [f"{n} seed {s}" for (n, s), j in jobs.items() if j.result() is None]
    for name in names:
        done = [s for s in seeds if jobs[(name, s)].result() is not None]
        runs = [jobs[(name, s)].result() for s in done]
        if not runs:
            continue
        lines += [f"**{name}**", "", "| seed | " + " | ".join(MEASURES) + " | wall [s] |",
                  "|---" * (len(MEASURES) + 2) + "|"]
        for seed, s in zip(done, runs):
            lines.append(f"| {seed} | " + " | ".join(f"{s.get(m, float('nan')):.4g}"
                                                     for m in MEASURES) + f" | {s['_wall']:.0f} |")
        summary = {}
        for label, k in (("mean", 0), ("standard deviation", 1), ("standard error", 2)):
            row = []
            for m in MEASURES:
                v = stats([s.get(m, float("nan")) for s in runs])
                summary.setdefault(m, {})[label] = v[k]
                row.append(f"{v[k]:.4g}")
            lines.append(f"| {label} | " + " | ".join(row) + " | |")
        lines.append("")
        result["cases"][name] = {"runs": [dict({m: s.get(m) for m in MEASURES}, seed=seed,
                                               wall_s=s["_wall"])
                                          for seed, s in zip(done, runs)],
                                 "summary": summary}
    if len(names) == 2 and all(n in result["cases"] for n in names):
        w = [result["cases"][n]["summary"]["wear_volume_mm3"] for n in names]
        ratio = w[1]["mean"] / w[0]["mean"] if w[0]["mean"] > 0 else float("nan")
        rel = math.hypot(w[0]["standard error"] / w[0]["mean"],
                         w[1]["standard error"] / w[1]["mean"]) if w[1]["mean"] > 0 else 0.0
        result["wear_ratio"] = {"mean": ratio, "standard error": ratio * rel}
        lines.append(f"{names[1]} / {names[0]} mean wear: {ratio:.3f} +- {ratio * rel:.3f} "
                     "(standard error)")
    if failed:
        lines.append("Failed (left out): " + ", ".join(failed))
    text = "\n".join(lines) + "\n"
    print(text, end="")
    with open(os.path.join(a.out, "ensemble.md"), "w") as f:
        f.write(text)
    with open(os.path.join(a.out, "ensemble.json"), "w") as f:
        json.dump(result, f, indent=1)
    if failed:
        sys.exit(1)


if __name__ == "__main__":
    main()
