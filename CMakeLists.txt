cmake_minimum_required(VERSION 3.25)
project(mdsph VERSION 0.1.0 LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(MDSPH_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(MDSPH_NATIVE "Optimise for the build machine (-march=native)" ON)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(VTK 9.1 REQUIRED COMPONENTS CommonCore CommonDataModel IOXML)
find_package(Boost 1.74 REQUIRED COMPONENTS program_options)
find_package(OpenMP REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(LUA REQUIRED IMPORTED_TARGET lua5.4)
find_package(doctest REQUIRED)

add_compile_options(-Wall -Wextra)
if(MDSPH_NATIVE AND CMAKE_BUILD_TYPE STREQUAL "Release")
  add_compile_options(-march=native)
endif()
if(MDSPH_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# Lua-side helpers (units, presets) are compiled into the binary so a run needs no install step.
file(READ ${CMAKE_SOURCE_DIR}/lua/prelude.lua MDSPH_PRELUDE_LUA)
configure_file(${CMAKE_SOURCE_DIR}/lua/prelude.cpp.in ${CMAKE_BINARY_DIR}/generated/prelude.cpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/lua/prelude.lua)

# engine/<physics>/*.cpp: every folder of engine/ is part of the library except the main().
file(GLOB_RECURSE MDSPH_ENGINE_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/engine/*.cpp)
list(REMOVE_ITEM MDSPH_ENGINE_SOURCES ${CMAKE_SOURCE_DIR}/engine/app/main.cpp)
file(GLOB MDSPH_LUA_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/lua/*.cpp)

add_library(mdsph_core STATIC ${MDSPH_ENGINE_SOURCES} ${MDSPH_LUA_SOURCES}
            ${CMAKE_BINARY_DIR}/generated/prelude.cpp)
target_include_directories(mdsph_core PUBLIC ${CMAKE_SOURCE_DIR})
target_compile_definitions(mdsph_core PUBLIC MDSPH_VERSION="${PROJECT_VERSION}")
target_link_libraries(mdsph_core PUBLIC Eigen3::Eigen ${VTK_LIBRARIES} Boost::program_options
                      OpenMP::OpenMP_CXX PkgConfig::LUA)

# The commit of the source tree, read when cmake configures (a later commit shows only after the
# next configure: `cmake -S . -B build`); "unknown" outside a git checkout (a release tarball).
# Only engine/app/build_info.cpp gets it, so a new commit recompiles that file alone.
set(MDSPH_COMMIT unknown)
find_package(Git QUIET)
if(GIT_FOUND)
  # The source tree must be the checkout's top (not a tarball unpacked inside another checkout).
  execute_process(COMMAND ${GIT_EXECUTABLE} -C ${CMAKE_SOURCE_DIR} rev-parse --show-toplevel
                  OUTPUT_VARIABLE git_top OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  execute_process(COMMAND ${GIT_EXECUTABLE} -C ${CMAKE_SOURCE_DIR} rev-parse --short HEAD
                  OUTPUT_VARIABLE git_head OUTPUT_STRIP_TRAILING_WHITESPACE
                  RESULT_VARIABLE git_failed ERROR_QUIET)
  file(REAL_PATH "${CMAKE_SOURCE_DIR}" source_real)
  if(git_top)
    file(REAL_PATH "${git_top}" git_top)
  endif()
  if(NOT git_failed AND git_head AND git_top STREQUAL source_real)
    set(MDSPH_COMMIT ${git_head})
    execute_process(COMMAND ${GIT_EXECUTABLE} -C ${CMAKE_SOURCE_DIR} diff --quiet HEAD
                    RESULT_VARIABLE git_dirty ERROR_QUIET)
    if(git_dirty)
      string(APPEND MDSPH_COMMIT "-dirty")
    endif()
  endif()
endif()
set_source_files_properties(
  ${CMAKE_SOURCE_DIR}/engine/app/build_info.cpp
  PROPERTIES COMPILE_DEFINITIONS
             "MDSPH_COMMIT=\"${MDSPH_COMMIT}\";MDSPH_BUILD_TYPE=\"${CMAKE_BUILD_TYPE}\";MDSPH_SOURCE_DIR=\"${CMAKE_SOURCE_DIR}\"")

add_executable(mdsph engine/app/main.cpp)
target_link_libraries(mdsph PRIVATE mdsph_core)
set_target_properties(mdsph PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# cmake --install build --prefix P: P/bin/mdsph, P/share/mdsph/scenes, P/share/mdsph/viz,
# P/share/doc/mdsph. The Lua prelude is compiled into the binary.
include(GNUInstallDirs)
install(TARGETS mdsph RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${CMAKE_SOURCE_DIR}/scenes/ DESTINATION ${CMAKE_INSTALL_DATADIR}/mdsph/scenes)
install(DIRECTORY ${CMAKE_SOURCE_DIR}/viz/ DESTINATION ${CMAKE_INSTALL_DATADIR}/mdsph/viz
        PATTERN "__pycache__" EXCLUDE)
install(DIRECTORY ${CMAKE_SOURCE_DIR}/docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR})

# A Debian package of the same files: `cd build && cpack -G DEB` writes mdsph_VERSION_ARCH.deb
# (installs under /usr; the run-time library dependencies are found by dpkg-shlibdeps).
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME mdsph)
set(CPACK_PACKAGE_VENDOR "mdsph developers")
set(CPACK_PACKAGE_CONTACT "mdsph developers")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
    "MD-SPH particle simulator for solids (Lennard-Jones atoms coupled to an elastic-plastic SPH continuum)")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "python3-vtk9, python3-numpy, python3-matplotlib")
include(CPack)

enable_testing()
add_subdirectory(tests)
