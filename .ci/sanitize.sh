#!/usr/bin/env bash
# The test suite once more, built with clang under AddressSanitizer + UndefinedBehaviorSanitizer
# (MDSPH_SANITIZE=ON) into ./build-asan: -O1, line tables only (file:line in the reports at a
# fraction of the -g build time), no -march=native. Any report ends its test with a failure.
# docs/fuzzing.md "Sanitizer stage" says what runs, what is left out and the measured times.
set -euo pipefail
cd "$(dirname "$0")/.."

# Left out here (doctest test-case names, wildcards; the Release pass runs them all). Each is a
# long physics run that the ASan build takes minutes over, and whose code paths the other cases
# of its file run as well, in shorter runs:
skip=(
  @SKIP@
)
exclude=$(IFS=,; echo "${skip[*]}")

CC=clang CXX=clang++ cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=None \
  -DCMAKE_CXX_FLAGS="-O1 -gline-tables-only" -DMDSPH_NATIVE=OFF -DMDSPH_SANITIZE=ON \
  -DMDSPH_TEST_EXCLUDE="$exclude" >/dev/null
cmake --build build-asan
# halt_on_error: the first report stops the process (UBSan is built without recovery too);
# detect_leaks: LeakSanitizer at exit; the symbolizer gives file:line in the stacks.
export ASAN_OPTIONS=halt_on_error=1:detect_leaks=1:abort_on_error=0
export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
export ASAN_SYMBOLIZER_PATH=${ASAN_SYMBOLIZER_PATH:-$(command -v llvm-symbolizer || true)}
ctest --test-dir build-asan --output-on-failure
