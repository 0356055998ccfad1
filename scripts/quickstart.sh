#!/usr/bin/env bash
# First README command: install what is missing, build, run the main job.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/deps.sh
bash scripts/build.sh
case_file=${1:-cases/grain_coupled_wfa.toml}
./build/coupling/abrade run "$case_file" -o runs/main
echo "results of $case_file are in $(pwd)/runs/main (summary.json, series.csv, results.h5, checkpoint.h5, vtk/); plots: /usr/bin/python3 viz/scripts/plot_results.py runs/main"
