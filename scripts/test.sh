#!/usr/bin/env bash
# Second README command: build and run the whole test suite (all labels but 'study',
# the long accuracy studies; run those with: ctest --test-dir build -L study).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/deps.sh
bash scripts/build.sh
ctest --test-dir build -j"$(nproc)" -LE study --output-on-failure --timeout 1500
