cmake_minimum_required(VERSION 3.20)
project(olc VERSION 0.2.0
        DESCRIPTION "Exact verifier for the theory of action-chunking Q-learning (Decoupled Q-Chunking)"
        LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
# Release at -O2, not CMake's -O3: on the 2-core reference machine the kernel
# compiles in about 20% less CPU time and the test suite runs as fast
# (docs/performance.md). A Release flag set other than CMake's default stays.
if(CMAKE_CXX_FLAGS_RELEASE STREQUAL "-O3 -DNDEBUG")
  set(CMAKE_CXX_FLAGS_RELEASE "-O2 -DNDEBUG" CACHE STRING "Flags used by the CXX compiler during RELEASE builds." FORCE)
endif()

# BUILD_TESTING=OFF builds the tools and libraries only and needs no
# GoogleTest (scripts/bootstrap.sh tools); ON adds tests/ and bench/.
option(BUILD_TESTING "Build the GoogleTest suites and register them with ctest" ON)

include(GNUInstallDirs)

# The project's own code builds at -Wall -Wextra; the flags stay out of the
# installed package (directory-scoped, not a usage requirement of olc::kernel).
add_compile_options(-Wall -Wextra)

find_package(Boost 1.74 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
# GMP and MPFR as imported targets olc::gmp and olc::mpfr (the same file is
# installed and included by olcConfig.cmake, so the export names no path).
include(cmake/olcMultiprecision.cmake)
if(NOT olc_multiprecision_FOUND)
  message(FATAL_ERROR "olc needs GMP and MPFR (Debian: libgmp-dev libmpfr-dev)")
endif()

# olc/version.hpp: the project version and the git commit at configure time.
include(cmake/version.cmake)

# The kernel, one library per layer (docs/architecture.md): each links only
# the layer below, and tests/layering checks that no header includes upward.
# Every template entry point is compiled once per scalar in its .cpp.
add_custom_target(olc_layering COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR} -P
                                          ${CMAKE_CURRENT_SOURCE_DIR}/cmake/check_layers.cmake
                  COMMENT "Checking that no include runs up the layers")
add_library(olc_mdp ${OLC_GENERATED_INCLUDE_DIR}/olc/version.cpp mdp/limits.cpp mdp/parallel.cpp mdp/scalar.cpp mdp/json_io.cpp mdp/distributions.cpp mdp/validate.cpp mdp/chunk_limit.cpp mdp/data_index.cpp
                    mdp/reachable.cpp)
target_include_directories(olc_mdp PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
                                          $<BUILD_INTERFACE:${OLC_GENERATED_INCLUDE_DIR}>
                                          $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/olc>)
target_compile_features(olc_mdp PUBLIC cxx_std_20)
add_dependencies(olc_mdp olc_layering)
target_link_libraries(olc_mdp PUBLIC Boost::headers nlohmann_json::nlohmann_json olc::mpfr olc::gmp)

add_library(olc_solvers solvers/semi_mdp.cpp solvers/optimal.cpp solvers/chunk_choice.cpp solvers/executed_value.cpp
                        solvers/chunk_values.cpp solvers/algorithms.cpp)
target_link_libraries(olc_solvers PUBLIC olc_mdp)

add_library(olc_properties
  properties/olc.cpp properties/variability.cpp properties/data_star.cpp properties/data_dynamics.cpp
  properties/open_loop_mix.cpp properties/shortcuts.cpp properties/suboptimality.cpp properties/determinism.cpp
  properties/facts.cpp properties/analysis.cpp properties/admissible.cpp
  properties/results/common.cpp properties/results/corollary_vb.cpp properties/results/prop_comparetight.cpp
  properties/results/thm_bcvbias.cpp properties/results/thm_compare.cpp properties/results/thm_ddyn_con.cpp
  properties/results/thm_lottery.cpp properties/results/thm_optvar.cpp properties/results/thm_ssf_bound.cpp
  properties/results/thm_suboptact.cpp properties/results/thm_suboptdqc.cpp)
target_link_libraries(olc_properties PUBLIC olc_solvers)

# olc::kernel: the whole kernel (instances, solvers, properties, constructions).
add_library(olc_kernel INTERFACE)
add_library(olc::kernel ALIAS olc_kernel)
target_link_libraries(olc_kernel INTERFACE olc_properties)
foreach(layer mdp solvers properties)
  add_library(olc::${layer} ALIAS olc_${layer})
  set_target_properties(olc_${layer} PROPERTIES EXPORT_NAME ${layer})
endforeach()
set_target_properties(olc_kernel PROPERTIES EXPORT_NAME kernel)

# What olc_check computes and reports (cli/check_report.hpp), shared with the
# Python module.
add_library(olc_check_report cli/check_report.cpp)
target_link_libraries(olc_check_report PUBLIC olc_kernel)
add_executable(olc_check cli/olc_check.cpp cli/check_text.cpp)
target_link_libraries(olc_check PRIVATE olc_check_report olc_importers CLI11::CLI11)

# Importers (docs/importers.md): a library any tool can link, and olc_import.
add_library(olc_importers mdp/import_common.cpp mdp/import_gymnasium.cpp mdp/import_mdptoolbox.cpp
                          mdp/import_prism.cpp mdp/import_behaviour.cpp mdp/import_instance.cpp)
target_link_libraries(olc_importers PUBLIC olc_mdp)
set_target_properties(olc_importers PROPERTIES EXPORT_NAME importers)
add_executable(olc_import cli/olc_import.cpp)
target_link_libraries(olc_import PRIVATE olc_importers olc_kernel CLI11::CLI11)
add_subdirectory(reports)

# The static libraries are linked into the Python module, a shared library.
set_target_properties(olc_mdp olc_solvers olc_properties olc_importers olc_check_report olc_reports
                      PROPERTIES POSITION_INDEPENDENT_CODE ON)

# Precompiled headers: every translation unit includes Boost.Multiprecision
# (mdp/scalar.hpp, about 5 s alone on the 2-core reference machine) and most
# nlohmann-json; compiled once they save 1 to 3 s of CPU per translation unit
# (docs/performance.md). One header set is shared by the kernel libraries,
# which have the same flags; OFF for compilers or tools that reject it.
option(OLC_PRECOMPILED_HEADERS "Compile the third-party headers once per flag set" ON)
set(OLC_PRECOMPILED_HEADER_LIST [["mdp/scalar.hpp"]] <nlohmann/json.hpp> <map> <optional> <string> <vector>)
if(OLC_PRECOMPILED_HEADERS)
  target_precompile_headers(olc_mdp PRIVATE ${OLC_PRECOMPILED_HEADER_LIST})
  # GCC 12 drops mdp/scalar.hpp's diagnostic pragmas from a precompiled
  # header, and mdp/scalar.cpp instantiates the Boost code they silence.
  set_source_files_properties(mdp/scalar.cpp PROPERTIES SKIP_PRECOMPILE_HEADERS ON)
  foreach(target olc_solvers olc_properties olc_importers olc_check_report olc_reports)
    target_precompile_headers(${target} REUSE_FROM olc_mdp)
  endforeach()
  target_precompile_headers(olc_check PRIVATE ${OLC_PRECOMPILED_HEADER_LIST})
  foreach(target olc_import olc_sweep olc_search)
    target_precompile_headers(${target} REUSE_FROM olc_check)
  endforeach()
endif()

# A build made once (the README's first command) compiles each library as a
# few unity translation units: the headers and the templates its files share
# are then compiled once per batch, not once per file (about 40% less CPU,
# docs/performance.md). Batches of 8 (OLC_UNITY_BATCH) keep olc_properties in
# three units that compile in parallel on the way to olc_check, the quickest
# first result; 0, one unit per library, is the least CPU for a whole build
# (scripts/bootstrap.sh tests). Off by default, so that an edit recompiles
# one file.
option(OLC_UNITY_BUILD "Compile each library as a few unity translation units" OFF)
set(OLC_UNITY_BATCH 8 CACHE STRING "Library files per unity translation unit (OLC_UNITY_BUILD; 0: a whole library)")
if(OLC_UNITY_BUILD)
  set_target_properties(olc_mdp olc_solvers olc_properties olc_importers olc_reports
                        PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE ${OLC_UNITY_BATCH})
  # Alone, as above: it needs its own diagnostic pragmas.
  set_source_files_properties(mdp/scalar.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
endif()

# The Python module olc (docs/python.md): on when pybind11 and Python's
# development files are found.
include(cmake/python.cmake)

# Always, so that a build directory switched to BUILD_TESTING=OFF no longer
# lists the suites it registered before (ctest then finds no tests).
enable_testing()
if(BUILD_TESTING)
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
  add_subdirectory(bench)
endif()

include(cmake/install.cmake)
