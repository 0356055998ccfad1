#!/bin/bash
# Strength of the virtual tests per micro failure stress: scatter over packings and
# trend with size (docs/validation.md, "Strength from virtual tests").
# usage: scripts/strength_study.sh [BUILD_DIR] [OUT_DIR]   (about 35 minutes on one core)
set -euo pipefail
build=${1:-build}
out=${2:-/tmp/abrade-strength-study}
abrade="$build/coupling/abrade"
here=$(cd "$(dirname "$0")/.." && pwd)
mkdir -p "$out"
run() { # name case overrides...
    local name=$1 case=$2
    shift 2
    [ -f "$out/$name/summary.json" ] && return 0 # done in an earlier call
    local args=()
    for o in "$@"; do args+=(--set "$o"); done
    OMP_NUM_THREADS=1 "$abrade" run "$here/$case" -q -o "$out/$name" "${args[@]}" >/dev/null
}
for seed in 1 2 3; do
    run "tension_60_s$seed" cases/verification/strength_tension.toml "body.seed=$seed"
    run "compression_60_s$seed" cases/verification/strength_tension.toml "body.seed=$seed" \
        'condition.pull.velocity=[0,0,-0.01]'
    run "compression_cm_60_s$seed" cases/verification/strength_tension.toml "body.seed=$seed" \
        'condition.pull.velocity=[0,0,-0.01]' micro.failure_criterion=coulomb_mohr
    # The bend case carries the calibrated strength: back to 1 GPa and its speed.
    run "bend_s$seed" cases/verification/strength_bend.toml "body.seed=$seed" \
        micro.failure_stress=1e9 'condition.press.velocity=[0,0,-0.002]'
    # The element-stress criterion (m 20) at 0.1 GPa: it breaks near its micro strength,
    # so compression and bend move faster to break in the same time.
    es=(micro.failure_criterion=element_stress micro.compressive_ratio=20 micro.failure_stress=1e8)
    run "tension_es_60_s$seed" cases/verification/strength_tension.toml "body.seed=$seed" \
        "${es[@]}" run.t_end=6e-6
    run "compression_es_60_s$seed" cases/verification/strength_tension.toml "body.seed=$seed" \
        "${es[@]}" 'condition.pull.velocity=[0,0,-0.04]' run.t_end=14e-6
    run "bend_es_s$seed" cases/verification/strength_bend.toml "body.seed=$seed" "${es[@]}" \
        'condition.press.velocity=[0,0,-0.006]' run.t_end=20e-6
done
# Size: the same element size in a larger cube (the platens' speed keeps the strain rate).
for size in 80 100; do
    n=$(/usr/bin/python3 -c "print(round(1150 * ($size / 60) ** 3))")
    for seed in 1 2 3; do
        run "tension_${size}_s$seed" cases/verification/strength_tension.toml "body.seed=$seed" \
            "body.size=[${size}e-6,${size}e-6,${size}e-6]" "body.element_count=$n" \
            "condition.pull.velocity=[0,0,$(/usr/bin/python3 -c "print(0.01 * $size / 60)")]" \
            "set.middle.min=[-1e-3,-1e-3,$(/usr/bin/python3 -c "print(${size}e-6 / 4)")]" \
            "set.middle.max=[1e-3,1e-3,$(/usr/bin/python3 -c "print(${size}e-6 * 3 / 4)")]"
    done
done
/usr/bin/python3 - "$out" <<'PY'
import json, statistics, sys, os
out = sys.argv[1]
def peak(name, column, per_newton):
    s = json.load(open(os.path.join(out, name, "summary.json")))
    return max(-s["measures_min"][column], s["measures_max"][column]) * per_newton, s["n_elements"]
rows = [("direct tension, 60 um cube", "tension_60", "top.force_z_sum", 1 / 3.6e-9),
        ("direct tension, 80 um cube", "tension_80", "top.force_z_sum", 1 / 6.4e-9),
        ("direct tension, 100 um cube", "tension_100", "top.force_z_sum", 1 / 1e-8),
        ("compression, von Mises, 60 um", "compression_60", "top.force_z_sum", 1 / 3.6e-9),
        ("compression, Coulomb-Mohr m 10, 60 um", "compression_cm_60", "top.force_z_sum", 1 / 3.6e-9),
        ("three-point bend, 180 x 40 x 40 um", "bend", "load.force_z_sum", 3.516e9),
        ("element stress m 20: direct tension, 60 um", "tension_es_60", "top.force_z_sum", 1 / 3.6e-9),
        ("element stress m 20: compression, 60 um", "compression_es_60", "top.force_z_sum", 1 / 3.6e-9),
        ("element stress m 20: three-point bend", "bend_es", "load.force_z_sum", 3.516e9)]
print("| test | elements | seed 1 | seed 2 | seed 3 | mean | scatter | per sigma_f_mu |")
print("|---|---|---|---|---|---|---|---|")
for label, stem, col, k in rows:
    v = [peak(f"{stem}_s{s}", col, k) for s in (1, 2, 3)]
    x = [a for a, _ in v]
    m = statistics.mean(x)
    print(f"| {label} | {v[0][1]} | " + " | ".join(f"{a / 1e6:.1f}" for a in x) +
          f" | {m / 1e6:.1f} MPa | {statistics.stdev(x) / m * 100:.1f} % | {m / (0.1e9 if 'es' in stem else 1e9):.4f} |")
PY
