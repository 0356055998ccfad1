#!/usr/bin/env bash
# Second README command: build and run the whole test suite (all labels but 'study',
# the long accuracy studies; run those with: ctest --test-dir build -L study), then
# the unit and verification tests under AddressSanitizer and UBSan.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/deps.sh
bash scripts/build.sh
ctest --test-dir build -j"$(nproc)" -LE study --output-on-failure --timeout 1500
# Then the unit and verification tests again under ASan and UBSan (build-asan).
bash scripts/sanitize.sh
