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

# BUILD_TESTING=OFF builds the tools and libraries only and needs no
# GoogleTest (scripts/bootstrap.sh tools); ON adds tests/ and bench/.
option(BUILD_TESTING "Build the GoogleTest suites and register them with ctest" ON)

include(GNUInstallDirs)

# The project's own code builds at -Wall -Wextra; the flags stay out of the
# installed package (directory-scoped, not a usage requirement of olc::kernel).
add_compile_options(-Wall -Wextra)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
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

add_library(olc_kernel mdp/scalar.cpp mdp/json_io.cpp)
add_library(olc::kernel ALIAS olc_kernel)
target_include_directories(olc_kernel PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
                                             $<BUILD_INTERFACE:${OLC_GENERATED_INCLUDE_DIR}>
                                             $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/olc>)
target_compile_features(olc_kernel PUBLIC cxx_std_20)
target_link_libraries(olc_kernel PUBLIC Eigen3::Eigen Boost::headers nlohmann_json::nlohmann_json olc::mpfr
                                        olc::gmp)
set_target_properties(olc_kernel PROPERTIES EXPORT_NAME kernel)

add_executable(olc_check cli/olc_check.cpp)
target_link_libraries(olc_check PRIVATE olc_importers CLI11::CLI11)

# Importers (docs/importers.md): a library any tool can link, and olc_import.
add_library(olc_importers mdp/import_common.cpp mdp/import_gymnasium.cpp mdp/import_mdptoolbox.cpp
                          mdp/import_prism.cpp mdp/import_behaviour.cpp mdp/import_instance.cpp)
target_link_libraries(olc_importers PUBLIC olc_kernel)
set_target_properties(olc_importers PROPERTIES EXPORT_NAME importers)
add_executable(olc_import cli/olc_import.cpp)
target_link_libraries(olc_import PRIVATE olc_importers CLI11::CLI11)
add_subdirectory(reports)

# Always, so that a build directory switched to BUILD_TESTING=OFF no longer
# lists the suites it registered before (ctest then finds no tests).
enable_testing()
if(BUILD_TESTING)
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
  add_subdirectory(bench)
endif()

include(cmake/install.cmake)
