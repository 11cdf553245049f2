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
