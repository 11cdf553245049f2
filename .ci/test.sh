#!/usr/bin/env bash
# The test suite: install what is missing, build, and run every test with ctest; then the same
# suite once more under AddressSanitizer + UBSan (.ci/sanitize.sh, docs/fuzzing.md).
set -euo pipefail
cd "$(dirname "$0")/.."
bash .ci/deps.sh
bash .ci/build.sh
ctest --test-dir build --output-on-failure -j2
bash .ci/sanitize.sh
