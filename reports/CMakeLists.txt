# Sweeps (bound versus actual as CSV), their gnuplot plots and the index
# page: the olc_reports library and the olc_sweep program.
add_library(olc_reports sweep.cpp sweeps_bias.cpp sweeps_suboptimality.cpp sweeps_closed_loop.cpp sweeps_lemmas.cpp plot.cpp index.cpp
            search.cpp)
add_library(olc::reports ALIAS olc_reports)
target_link_libraries(olc_reports PUBLIC olc_kernel)
set_target_properties(olc_reports PROPERTIES EXPORT_NAME reports)
# thm:ssf-bound's sweep perturbs the instance olc_search found hardest
# (reports/search/thm_ssf_bound.json): compiled in, so that olc_sweep needs no source tree.
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/search/thm_ssf_bound.json OLC_SSF_SEARCH_JSON)
configure_file(ssf_search_instance.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/reports/ssf_search_instance.hpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS search/thm_ssf_bound.json)
target_include_directories(olc_reports PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)

add_executable(olc_sweep ${PROJECT_SOURCE_DIR}/cli/olc_sweep.cpp)
target_link_libraries(olc_sweep PRIVATE olc_reports CLI11::CLI11)
target_compile_definitions(olc_sweep PRIVATE OLC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# Beside olc_check at the top of the build tree.
set_target_properties(olc_sweep PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# olc_search (docs/search.md): worst-case search for a result's bound.
add_executable(olc_search ${PROJECT_SOURCE_DIR}/cli/olc_search.cpp)
target_link_libraries(olc_search PRIVATE olc_reports CLI11::CLI11)
set_target_properties(olc_search PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
