#!/usr/bin/env bash
# Build one libFuzzer target with clang into build-fuzz/ and run it on its seed corpus
# (docs/fuzzing.md).
#   tests/fuzz/run.sh xyz|csv|scene [EXECUTIONS] [more libFuzzer options...]
# EXECUTIONS defaults to 1000000. New inputs go to build-fuzz/corpus/TARGET (the seeds in
# tests/fuzz/corpus/TARGET are only read); a crash is written as build-fuzz/crash-* and the
# script exits non-zero.
set -euo pipefail
cd "$(dirname "$0")/../.."
target=${1:-}
case "$target" in
  xyz | csv | scene) ;;
  *)
    echo "usage: tests/fuzz/run.sh xyz|csv|scene [EXECUTIONS] [libFuzzer options]" >&2
    exit 2
    ;;
esac
runs=${2:-1000000}
shift $(($# < 2 ? $# : 2))
if [[ ! -f build-fuzz/CMakeCache.txt ]]; then
  CC=clang CXX=clang++ cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=None \
    -DCMAKE_CXX_FLAGS="-O1 -gline-tables-only" -DMDSPH_NATIVE=OFF -DMDSPH_SANITIZE=ON \
    -DMDSPH_FUZZ=ON >/dev/null
fi
cmake --build build-fuzz --target "fuzz_$target"
mkdir -p "build-fuzz/corpus/$target"
cd build-fuzz
# halt_on_error: the first report ends the run; the scene target sets its own allocation cap.
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
exec "./fuzz_$target" -runs="$runs" -timeout=30 -rss_limit_mb=4096 -print_final_stats=1 "$@" \
  "corpus/$target" "../tests/fuzz/corpus/$target"
