#!/usr/bin/env bash
# scripts/ensemble.py runs a case over packings and reports their mean and scatter;
# viz/scripts/ensemble_plot.py draws it. A small heated cap over two packings, then a
# third added with --reuse, then a run that fails.
set -euo pipefail
abrade=$1; src=$2
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
cp "$src/tests/data/heated_cap_small.toml" "$dir/small.toml"
ens=(/usr/bin/python3 "$src/scripts/ensemble.py" "$dir/small.toml" --out "$dir/e" -j 2
     --abrade "$abrade")
"${ens[@]}" --seeds 1,2 > "$dir/first.txt"
/usr/bin/python3 - "$dir/e/ensemble.json" <<'PY'
import json, math, statistics, sys
e = json.load(open(sys.argv[1]))
runs = e["cases"]["small"]["runs"]
assert [r["seed"] for r in runs] == [1, 2], runs
m = "peak_grain_temperature_C"
v = [r[m] for r in runs]
# Each packing is its own body: the two seeds must not give the same run.
assert v[0] != v[1], f"seeds 1 and 2 gave the same {m}: {v}"
s = e["cases"]["small"]["summary"][m]
assert s["mean"] == statistics.fmean(v), (s, v)
assert math.isclose(s["standard error"], statistics.stdev(v) / math.sqrt(2), rel_tol=1e-12), s
print(f"ensemble: {m} {v}, mean {s['mean']:.6g} +- {s['standard error']:.3g}")
PY
test -s "$dir/e/bodies/small_seed1.h5" && test -s "$dir/e/bodies/small_seed2.h5"
! cmp -s "$dir/e/bodies/small_seed1.h5" "$dir/e/bodies/small_seed2.h5" ||
  { echo "the two packings' bodies are the same file"; exit 1; }
# --reuse takes the completed runs as they are and runs only the new seed.
before=$(stat -c %Y "$dir/e/small_seed1/summary.json")
sleep 1.1
"${ens[@]}" --seeds 1,2,3 --reuse > "$dir/second.txt"
after=$(stat -c %Y "$dir/e/small_seed1/summary.json")
[ "$before" = "$after" ] || { echo "--reuse ran seed 1 again"; exit 1; }
/usr/bin/python3 -c "
import json, sys
e = json.load(open('$dir/e/ensemble.json'))
assert [r['seed'] for r in e['cases']['small']['runs']] == [1, 2, 3]
"
/usr/bin/python3 "$src/viz/scripts/ensemble_plot.py" "$dir/e/ensemble.json=three" \
  --measure peak_grain_temperature_C --ref small=40 --out "$dir/e.png"
head -c 8 "$dir/e.png" | od -An -c | grep -q "P   N   G" || { echo "no PNG"; exit 1; }
# A run that fails is named, left out, and the script exits 1.
if "${ens[@]}" --seeds 4 --set run.t_end=-1 > "$dir/bad.txt" 2> "$dir/bad.err"; then
  echo "a failing run did not fail the ensemble"; exit 1
fi
grep -q "Failed (left out): small seed 4" "$dir/bad.txt" || { cat "$dir/bad.txt"; exit 1; }
echo "ensemble script: two packings, one reused and one added, a plot, a failure named"
