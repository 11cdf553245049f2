# libFuzzer targets (clang only; docs/fuzzing.md). Configured by tests/CMakeLists.txt when
# MDSPH_FUZZ=ON, together with MDSPH_SANITIZE=ON (AddressSanitizer + UndefinedBehaviorSanitizer):
#   fuzz_xyz    the extended-XYZ reader (read_extended_xyz, engine/build/builders.cpp)
#   fuzz_csv    the calibration history reader and the fit (engine/app/calibration.cpp)
#   fuzz_scene  the scene loader (load_scene, lua/scene_script.cpp) and the pipeline's checks,
#               as `mdsph plan` runs them: nothing is written, Lua is capped in instructions and
#               memory
# tests/fuzz/run.sh configures build-fuzz/ and runs one of them.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "MDSPH_FUZZ needs clang (libFuzzer): configure with CXX=clang++")
endif()
if(NOT MDSPH_SANITIZE)
  message(FATAL_ERROR "MDSPH_FUZZ needs MDSPH_SANITIZE=ON (the fuzzers find what ASan/UBSan catch)")
endif()
# Coverage instrumentation for the library the fuzzers drive; the targets link libFuzzer's main.
target_compile_options(mdsph_core PRIVATE -fsanitize=fuzzer-no-link)
foreach(target IN ITEMS xyz csv scene)
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_link_libraries(fuzz_${target} PRIVATE mdsph_core)
  target_compile_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  set_target_properties(fuzz_${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
endforeach()
