#!/bin/bash
# The heated face (cases/verification/heated_face.toml) over packings: for each
# body.seed given, E and nu from the tensile case on the same packing, the face
# layer after 4 us and at a uniform 520 C, the inner slab at 520 C, against
# -E eps_th / (1 - nu). Usage: bash scripts/heated_face_packings.sh "1 2 3" (about
# 6 s a packing; writes under $TMPDIR or /tmp). The secant strain at 520 C is
# Munro's default table's (material.expansion_*), as the case takes it.
set -euo pipefail
cd "$(dirname "$0")/.."
A=build/coupling/abrade
for s in $1; do
  d=${TMPDIR:-/tmp}/abrade_heated_face_$s
  mkdir -p "$d"
  $A run cases/verification/tensile.toml -q -o "$d/t" --set body.seed=$s >/dev/null
  $A run cases/verification/heated_face.toml -q -o "$d/u" --set body.seed=$s --set thermal.initial_temperature=520 --set run.t_end=2e-6 >/dev/null
  $A run cases/verification/heated_face.toml -q -o "$d/h" --set body.seed=$s >/dev/null
  /usr/bin/python3 - $d $s <<'PY'
import csv, sys
d, s = sys.argv[1], sys.argv[2]
def last(f):
    rows = list(csv.DictReader(open(f)))
    return rows[-1]
t = last(d + "/t/series.csv"); u = last(d + "/u/series.csv"); h = last(d + "/h/series.csv")
area = 60e-6 * 60e-6
ez = float(t["middle.strain_zz"]); E = -float(t["top.force_z_sum"]) / area / ez
nu = -0.5 * (float(t["middle.strain_xx"]) + float(t["middle.strain_yy"])) / ez
# secant strain at 520 C from Munro's table (the case default), linear between 500 and 1000 C
a = 7.20e-6 + (8.07e-6 - 7.20e-6) * 20 / 500
exp = -E * a * 500 / (1 - nu)
face = 0.5 * (float(h["face.stress_xx_Pa"]) + float(h["face.stress_yy_Pa"]))
fu = 0.5 * (float(u["face.stress_xx_Pa"]) + float(u["face.stress_yy_Pa"]))
slab_u = 0.5 * (float(u["slab.stress_xx_Pa"]) + float(u["slab.stress_yy_Pa"]))
print(f"seed {s}: E {E/1e9:.2f} GPa nu {nu:.4f} closed form {exp/1e6:.1f} MPa; face {face/1e6:.1f} ({100*(face/exp-1):+.1f} %), face uniform {fu/1e6:.1f} ({100*(fu/exp-1):+.1f} %), slab uniform {100*(slab_u/exp-1):+.1f} %, transient vs own uniform {100*(face/fu-1):+.1f} %")
PY
done
