file(GLOB MDSPH_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(mdsph_tests main.cpp ${MDSPH_TEST_SOURCES})
target_link_libraries(mdsph_tests PRIVATE mdsph_core doctest::doctest)
target_compile_definitions(mdsph_tests PRIVATE MDSPH_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                                               MDSPH_BINARY_DIR="${CMAKE_BINARY_DIR}")
# One ctest entry per test file, named after it without test_ and .cpp (test_bridge.cpp ->
# bridge), so that `ctest -R bridge` runs one file's cases (doctest's source-file filter -sf).
# Together they run exactly the cases of one `mdsph_tests` run. Each entry gets its own TMPDIR
# under the build tree: the tests' temp_dir() names are unique within a file but not across files
# (test_sph and test_tlsph both run scenes/plate.lua into mdsph_test_sphscene_plate), and other
# checkouts running their tests on the same machine use /tmp too; so `ctest -j` is safe.
# Except `scenes`: its Lua syntax-error case looks for the scene's full path in the message, and
# Lua shortens chunk names over 59 characters ("...ts/tmp/scenes/..."); its temp_dir() names are
# unique across files, so it keeps the system temp directory.
# TIMEOUT (wall clock, s): a few times the run time on a 2-core machine shared with builds
# (bridge took 13 min of wall clock for 5 min of CPU there), at least 300 s.
set(MDSPH_TEST_TIMEOUTS threads=900 graded=900 bridge=1800 rotation=1200 scenes=900 sph=900 tlsph=900 calibration=900
                        nve=900 constitutive=600 output=600)
# MDSPH_TEST_EXCLUDE: doctest test-case names (wildcards, comma-separated) that every entry
# leaves out; the sanitizer pass of the CI (.ci/sanitize.sh) sets it to skip its slowest cases.
set(MDSPH_TEST_EXCLUDE "" CACHE STRING "doctest test cases (wildcards, comma-separated) to skip")
set(MDSPH_TEST_FLAGS --no-intro=true)
if(MDSPH_TEST_EXCLUDE)
  list(APPEND MDSPH_TEST_FLAGS "--test-case-exclude=${MDSPH_TEST_EXCLUDE}")
endif()
foreach(src IN LISTS MDSPH_TEST_SOURCES)
  get_filename_component(stem ${src} NAME_WE)
  string(REGEX REPLACE "^test_" "" name ${stem})
  add_test(NAME ${name} COMMAND mdsph_tests ${MDSPH_TEST_FLAGS} --source-file=*/${stem}.cpp)
  set(timeout 300)
  foreach(entry IN LISTS MDSPH_TEST_TIMEOUTS)
    if(entry MATCHES "^${name}=([0-9]+)$")
      set(timeout ${CMAKE_MATCH_1})
    endif()
  endforeach()
  set_tests_properties(${name} PROPERTIES TIMEOUT ${timeout})
  # Waiting threads sleep rather than spin (what the mdsph executable sets for itself): tests
  # run two at a time beside other work.
  set_property(TEST ${name} APPEND PROPERTY ENVIRONMENT OMP_WAIT_POLICY=passive)
  if(NOT name STREQUAL "scenes")
    set(tmp ${CMAKE_CURRENT_BINARY_DIR}/tmp/${name})
    file(MAKE_DIRECTORY ${tmp})
    set_property(TEST ${name} APPEND PROPERTY ENVIRONMENT TMPDIR=${tmp})
  endif()
endforeach()
add_test(NAME cli_exit_codes
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_exit_codes.sh $<TARGET_FILE:mdsph>
                 ${CMAKE_SOURCE_DIR})
set_tests_properties(cli_exit_codes PROPERTIES TIMEOUT 300)

# run.json (every outcome of a run), the scene lookup by name and --version.
# (tests/run_record.sh; the doctest entry run_record checks the pieces: test_run_record.cpp)
add_test(NAME run_json COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_record.sh $<TARGET_FILE:mdsph>
                               ${CMAKE_SOURCE_DIR})
set_tests_properties(run_json PROPERTIES TIMEOUT 300 ENVIRONMENT OMP_WAIT_POLICY=passive)
# mdsph batch: a sweep with a bad row, resume, refusals, SIGTERM (tests/batch.sh).
add_test(NAME batch_sweep COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/batch.sh $<TARGET_FILE:mdsph>
                            ${CMAKE_SOURCE_DIR})
set_tests_properties(batch_sweep PROPERTIES TIMEOUT 300 ENVIRONMENT OMP_WAIT_POLICY=passive)
# docs/tutorial.md: every command of its sh blocks runs, then its outputs are checked (~3 min).
add_test(NAME tutorial COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tutorial.sh $<TARGET_FILE:mdsph>
                               ${CMAKE_SOURCE_DIR})
set_tests_properties(tutorial PROPERTIES TIMEOUT 900 ENVIRONMENT OMP_WAIT_POLICY=passive)
# cmake --install of this build into a temporary prefix, and the installed binary run from
# another folder (it finds the shipped scene in PREFIX/share/mdsph/scenes).
add_test(NAME install COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install.sh ${CMAKE_BINARY_DIR})
set_tests_properties(install PROPERTIES TIMEOUT 300 ENVIRONMENT OMP_WAIT_POLICY=passive)

# Robustness: restart bit-identity (with kill -9 and SIGTERM), full disks and I/O errors, and
# output safety (links, the manifest, the lock: output_safety.sh).
foreach(name restart disk_full output_safety)
  add_test(NAME ${name} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/robustness/${name}.sh
                                $<TARGET_FILE:mdsph> ${CMAKE_SOURCE_DIR})
  set_tests_properties(${name} PROPERTIES TIMEOUT 600 ENVIRONMENT OMP_WAIT_POLICY=passive)
endforeach()

# The bad-input corpus (tests/bad_input/run.sh): every case's exit status and message.
add_test(NAME bad_input COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/bad_input/run.sh
                                $<TARGET_FILE:mdsph> ${CMAKE_SOURCE_DIR})
set_tests_properties(bad_input PROPERTIES TIMEOUT 600 ENVIRONMENT OMP_WAIT_POLICY=passive)

# The PVD/VTU series of the LJ crystal scene must be readable by python3-vtk9 with every array.
find_program(SYSTEM_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(SYSTEM_PYTHON3)
  add_test(NAME vtu_readable_by_python_vtk
           COMMAND bash -c "set -e; d=$(mktemp -d); trap 'rm -rf $d' EXIT; \
$<TARGET_FILE:mdsph> run ${CMAKE_SOURCE_DIR}/scenes/lj_crystal.lua --out $d --set cells=2 \
--set steps=20 --set vtk_every=10 >/dev/null 2>&1; \
${SYSTEM_PYTHON3} ${CMAKE_SOURCE_DIR}/viz/check_vtu.py $d/particles.pvd")
endif()

# The nanoindentation figures (viz/plot_von_mises_map.py, plot_indent_history.py) draw from a
# tiny run; the pvbatch script is only byte-compiled (ParaView is not installed beside VTK 9).
if(SYSTEM_PYTHON3)
  add_test(NAME viz_scripts COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/viz_scripts.sh
                                    $<TARGET_FILE:mdsph> ${CMAKE_SOURCE_DIR})
  set_tests_properties(viz_scripts PROPERTIES TIMEOUT 300)
endif()

# libFuzzer targets (clang, with MDSPH_SANITIZE=ON): tests/fuzz/run.sh, docs/fuzzing.md.
option(MDSPH_FUZZ "Build the libFuzzer targets of tests/fuzz (clang only)" OFF)
if(MDSPH_FUZZ)
  add_subdirectory(fuzz)
endif()

# What accuracy costs in time (issue 17): the quick mode of tests/validation/accuracy_cost.sh
# runs every study of viz/accuracy_cost/ at small sizes and asserts their points and orderings.
if(SYSTEM_PYTHON3)
  add_test(NAME accuracy_cost_quick
           COMMAND bash ${CMAKE_SOURCE_DIR}/tests/validation/accuracy_cost.sh --quick
                   --build ${CMAKE_BINARY_DIR} --out ${CMAKE_BINARY_DIR}/accuracy-cost-quick
           WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  set_tests_properties(accuracy_cost_quick PROPERTIES TIMEOUT 900
                       ENVIRONMENT OMP_WAIT_POLICY=passive)
endif()

# `ctest --test-dir build -L quick`: the inner loop, the entries that take seconds on a 2-core
# machine (under a minute together): every unit-test file but the long physics ones, the CLI,
# run-record, batch and output-safety scripts, the bad-input corpus.
set(MDSPH_QUICK_TESTS batch builders calibration constitutive cubic inputs lammps_data limits lj_kernel
                      lj_lammps lj_lattice neighbor_list nve output pipeline registry run_record
                      scenes setup_checks spatial_sort sph_kernel watchdog xyz_writer
                      cli_exit_codes run_json batch_sweep disk_full output_safety bad_input)
foreach(t IN LISTS MDSPH_QUICK_TESTS)
  if(TEST ${t})
    set_property(TEST ${t} APPEND PROPERTY LABELS quick)
  endif()
endforeach()
