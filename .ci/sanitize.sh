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
  "Bridge: an isolated coupled slab*"      # 10^4 steps of the coupled slab, five options
  "Bridge patch test*"                      # uniaxial strain across the interface, five options
  "nanoindent scene*"                       # the README scene, two short runs
  "Bridge: a compressive pulse*"            # a pulse through the hybrid slab
  "Free spinning cylinder*"                 # two revolutions
  "Driven cylinder*"                        # three revolutions
  "nanoindentation (README scene*"          # test_threads: the README scene on 1 and 2 threads
  "rotating cylinder (total-Lagrangian*"    # test_threads: the cylinder on 1 and 2 threads
  "graded SPH: the graded plate*"           # plate periods, graded and uniform
  "graded SPH: a longitudinal pulse*"       # a pulse through a level step
  "graded SPH: multiple time stepping*"     # 10^4 steps (the short mts patch test stays)
  "graded SPH: an elastic graded block*"    # 2 x 4000 steps
  "graded SPH in 3-D: every pair force*"    # 4000 steps of the shell block (the 3-D patch test stays)
  "cubic: the LJ cubic block on 8 dt*"      # 4800 steps of three blocks (the 8 dt energy)
  "SPH scene:*"                             # P-wave column, plate period, tension curves
  "TLSPH scene:*"                           # plate period
  "NVE: LJ crystal at 20 K*"                # 10 ps of NVE
  "NVE: energy fluctuation*"                # the same at three time steps
  "bridge_pulse scene? lj_cubic*"           # four pulses through the interface (9 min here;
                                            # ? for the name's comma, the list's separator)
  "cubic: a longitudinal front*"            # wave fronts in two SPH columns (4 min here)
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
export MDSPH_SANITIZER_PASS=1  # tests/robustness/restart.sh runs its short version
export ASAN_SYMBOLIZER_PATH=${ASAN_SYMBOLIZER_PATH:-$(command -v llvm-symbolizer || true)}
# Two entries that only replay physics runs other entries check under the sanitizers: the
# tutorial (four nanoindentation runs; its commands, mdsph batch and XYZWriter, are covered by
# batch_sweep and xyz_writer) and the quick accuracy-cost report (the same scenes' runs).
ctest --test-dir build-asan --output-on-failure -j2 -E "^(tutorial|accuracy_cost_quick)$"
