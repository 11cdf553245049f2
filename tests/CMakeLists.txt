file(GLOB MDSPH_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(mdsph_tests main.cpp ${MDSPH_TEST_SOURCES})
target_link_libraries(mdsph_tests PRIVATE mdsph_core doctest::doctest)
target_compile_definitions(mdsph_tests PRIVATE MDSPH_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                                               MDSPH_BINARY_DIR="${CMAKE_BINARY_DIR}")
# One ctest entry per doctest test case would be nicer, but one process keeps CI output short;
# doctest prints every failing assertion with its values.
add_test(NAME unit_and_physics COMMAND mdsph_tests --no-intro=true)
add_test(NAME cli_exit_codes
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_exit_codes.sh $<TARGET_FILE:mdsph>
                 ${CMAKE_SOURCE_DIR})
set_tests_properties(unit_and_physics cli_exit_codes PROPERTIES TIMEOUT 900)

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
