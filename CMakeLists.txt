cmake_minimum_required(VERSION 3.20)
project(olc LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(GTest REQUIRED)
find_library(GMP_LIBRARY gmp REQUIRED)
find_library(MPFR_LIBRARY mpfr REQUIRED)

add_library(olc_kernel mdp/scalar.cpp mdp/json_io.cpp)
target_include_directories(olc_kernel PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(olc_kernel PUBLIC Eigen3::Eigen Boost::headers nlohmann_json::nlohmann_json
                                        ${MPFR_LIBRARY} ${GMP_LIBRARY})
target_compile_options(olc_kernel PUBLIC -Wall -Wextra)

add_executable(olc_check cli/olc_check.cpp)
target_link_libraries(olc_check PRIVATE olc_kernel CLI11::CLI11)

# Importers (docs/importers.md): a library any tool can link, and olc_import.
add_library(olc_importers mdp/import_common.cpp mdp/import_gymnasium.cpp mdp/import_mdptoolbox.cpp
                          mdp/import_prism.cpp mdp/import_behaviour.cpp)
target_link_libraries(olc_importers PUBLIC olc_kernel)
add_executable(olc_import cli/olc_import.cpp)
target_link_libraries(olc_import PRIVATE olc_importers CLI11::CLI11)
add_subdirectory(reports)

enable_testing()
add_subdirectory(tests)
add_subdirectory(bench)
