#!/bin/bash
# Peer benchmark (issue 20, not in CI): abrade's pair contacts against LAMMPS
# `gran/hooke/history` on the same body, the paper's bottom zone (4,824 elements,
# 16,006 touching pairs), its bonds left out so every touching pair is a contact.
# Both take the same step, far below the critical one (abrade's estimate times
# 1e-4), so the body holds still and every step evaluates the same pairs; each
# round runs abrade then LAMMPS, on one thread / one rank and on two threads / two
# MPI ranks, and the median of the per-round ratios of time per step is printed.
# The same law on both sides: a normal spring-dashpot, a tangential spring with
# history (k_t = 2/7 k_n), a Coulomb limit (mu 0.23) and torques: abrade's
# pair_contact with pair_friction, LAMMPS's gran/hooke/history. The dashpots differ
# in form (abrade's from a restitution coefficient, LAMMPS's a rate times the
# reduced mass), not in cost. Installs Debian's lammps when missing (root or
# sudo). Yade's package is left out: installing it removes libvtk9-dev.
# usage: scripts/peer_lammps.sh [BUILD_DIR] [ROUNDS] [STEPS]   (about 2 minutes)
set -euo pipefail
build=${1:-build}
rounds=${2:-3}
steps=${3:-3000}
here=$(cd "$(dirname "$0")/.." && pwd)
abrade="$here/$build/coupling/abrade"
out=$(mktemp -d /tmp/abrade-peer.XXXXXX)
if ! command -v lmp >/dev/null; then
    sudo=""; [ "$(id -u)" -ne 0 ] && sudo="sudo"
    $sudo apt-get install -y -qq --no-install-recommends lammps
fi
body="$here/cases/paper/bottom_zone_body.h5"
total_mass=1e10
cat >"$out/case.toml" <<TOML
[case]
name = "peer_contacts"
[body]
shape = "cap"
diameter = "300 um"
top_radius = "106 um"
element_radius = 2.9003e-6
file = "$body"
[effects]
list = ["pair_contact", "pair_friction"]
[contact]
friction_grain = 0.23
[micro]
mass_scaling = "total_mass"
total_mass = $total_mass
[run]
dt_factor = 1e-4
t_end = 1e-30
output_interval = 1e30
[output]
vtk = false
results_h5 = false
TOML
# abrade's step for this body, then the LAMMPS data file with the same masses.
OMP_NUM_THREADS=1 "$abrade" run "$out/case.toml" -q -o "$out/dt" >/dev/null
dt=$(/usr/bin/python3 -c "import json; print(repr(json.load(open('$out/dt/summary.json'))['dt_s']))")
pairs=$(/usr/bin/python3 - "$body" "$out/body.data" "$total_mass" <<'PY'
import sys, h5py, numpy as np
from scipy.spatial import cKDTree
f = h5py.File(sys.argv[1], "r")
x, r = f["position"][:], f["radius"][:]
rho = float(sys.argv[3]) / np.sum(4.0 / 3.0 * np.pi * r**3)
lo, hi = x.min(0) - 5 * r.max(), x.max(0) + 5 * r.max()
with open(sys.argv[2], "w") as o:
    o.write(f"abrade bottom-zone body\n\n{len(r)} atoms\n1 atom types\n\n")
    for a, l, h in zip("xyz", lo, hi):
        o.write(f"{l:.12e} {h:.12e} {a}lo {a}hi\n")
    o.write("\nAtoms # sphere\n\n")
    for i in range(len(r)):
        o.write(f"{i + 1} 1 {2 * r[i]:.12e} {rho:.12e} {x[i, 0]:.12e} {x[i, 1]:.12e} {x[i, 2]:.12e}\n")
pairs = cKDTree(x).query_pairs(2 * r.max())
print(sum(1 for i, j in pairs if np.linalg.norm(x[i] - x[j]) < r[i] + r[j]))
PY
)
cat >"$out/in.peer" <<'LMP'
units si
atom_style sphere
boundary m m m
newton off
comm_modify vel yes
read_data body.data
pair_style gran/hooke/history 1e6 2.857e5 1.0 0.5 0.23 1
pair_coeff * *
neighbor 0.3e-6 bin
neigh_modify delay 0 every 1 check yes
fix 1 all nve/sphere
timestep ${dt}
thermo 100000
run ${steps}
LMP
t_end=$(/usr/bin/python3 -c "print(repr($dt * $steps))")
abrade_step() { # threads -> seconds per step (every step on that many: run.threads = all)
    OMP_NUM_THREADS=$1 "$abrade" run "$out/case.toml" -q -o "$out/a$1" --set "run.t_end=$t_end" \
        --set run.threads=all >/dev/null
    /usr/bin/python3 -c "import json; s = json.load(open('$out/a$1/summary.json')); print(s['mechanics_wall_s'] / s['steps'])"
}
lammps_step() { # ranks -> seconds per step
    local cmd=(lmp)
    [ "$1" -gt 1 ] && cmd=(mpirun --allow-run-as-root --oversubscribe -np "$1" lmp)
    (cd "$out" && OMP_NUM_THREADS=1 "${cmd[@]}" -in in.peer -var dt "$dt" -var steps "$steps" \
        -log none -screen "lmp$1.out" >/dev/null)
    local loop
    loop=$(awk '/^Loop time/ {print $4}' "$out/lmp$1.out")
    local left
    left=$(awk '/^Total # of neighbors/ {print $6}' "$out/lmp$1.out")
    echo "$(/usr/bin/python3 -c "print($loop / $steps)") $left"
}
echo "body: 4,824 elements, $pairs touching pairs, $steps steps of $dt s, $rounds rounds"
for n in 1 2; do
    ratios=()
    for r in $(seq "$rounds"); do
        a=$(abrade_step "$n")
        read -r l neighbours <<<"$(lammps_step "$n")"
        ratio=$(/usr/bin/python3 -c "print($l / $a)")
        ratios+=("$ratio")
        /usr/bin/python3 -c "print(f'  {$n} thread(s)/rank(s), round $r: abrade {$pairs / $a / 1e6:.1f} M pair updates/s, LAMMPS {$pairs / $l / 1e6:.1f} M (its list at the end: $neighbours pairs): abrade / LAMMPS {$ratio:.2f}x')"
    done
    joined=$(IFS=,; echo "${ratios[*]}")
    /usr/bin/python3 -c "import statistics; print(f'{$n} thread(s) / rank(s): abrade / LAMMPS gran/hooke/history, median of rounds: {statistics.median([$joined]):.2f}x')"
done
echo "files: $out"
