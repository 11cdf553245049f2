#!/usr/bin/env bash
# The test suite: install what is missing, build, and run every test with ctest.
set -euo pipefail
cd "$(dirname "$0")/.."
bash .ci/deps.sh
bash .ci/build.sh
ctest --test-dir build --output-on-failure
