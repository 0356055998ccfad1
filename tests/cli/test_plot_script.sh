#!/usr/bin/env bash
# The plot script turns a small coupled run's results into PNG figures.
set -euo pipefail
abrade=$1; src=$2
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
cp "$src/tests/data/heated_cap_small.toml" "$dir/case.toml"
"$abrade" run "$dir/case.toml" -q -o "$dir/out"
/usr/bin/python3 "$src/viz/scripts/plot_results.py" "$dir/out"
for f in wear.png temperature.png beams.png profile.png; do
  test -s "$dir/out/plots/$f" || { echo "missing $f"; exit 1; }
  head -c 8 "$dir/out/plots/$f" | od -An -c | grep -q "P   N   G" || { echo "$f is not a PNG"; exit 1; }
done
echo "plot script: 4 PNGs written"
# The ParaView view's plan, read with VTK's Python module (ParaView is not needed).
plan=$(/usr/bin/python3 "$src/viz/scripts/paraview_view.py" "$dir/out" --check)
echo "$plan"
grep -q "coloured by 'temperature \[K\]'" <<<"$plan" || { echo "elements not coloured by temperature"; exit 1; }
grep -q "coloured by 'broken'" <<<"$plan" || { echo "beams not coloured by broken"; exit 1; }
grep -q "third body: True" <<<"$plan" || { echo "no third-body array"; exit 1; }
