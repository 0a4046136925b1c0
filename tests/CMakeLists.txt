include(GoogleTest)

# The suites are checks around kernel calls, and the kernel is optimised in its
# libraries: at -O1 a suite compiles in 55-65% of the CPU time of -O3 and runs
# as fast (measured on test_thm_optvar, test_thm_compare, test_reference).
add_compile_options($<$<CONFIG:Release>:-O1>)

# olc_test(NAME SOURCE LABELS...): one GoogleTest executable, its tests
# discovered by ctest and labelled (ctest -L LABEL runs one result alone).
function(olc_test name source)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE olc_kernel GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE OLC_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             OLC_CHECK_BINARY="$<TARGET_FILE:olc_check>")
  # The suites share one precompiled header set (the kernel's, plus
  # GoogleTest): the first suite compiles it, the others reuse it.
  if(OLC_PRECOMPILED_HEADERS)
    if(NOT olc_first_suite)
      set(olc_first_suite ${name} PARENT_SCOPE)
      target_precompile_headers(${name} PRIVATE ${OLC_PRECOMPILED_HEADER_LIST} <gtest/gtest.h>)
    else()
      target_precompile_headers(${name} REUSE_FROM ${olc_first_suite})
    endif()
  endif()
  if(source MATCHES "^cli/")  # only the command-line suites run the binary
    add_dependencies(${name} olc_check)
  endif()
  # gtest_discover_tests (CMake 3.25) cannot pass a list of labels, so several
  # labels become one "a,b" label; ctest -L takes a regular expression, so
  # ctest -L a and ctest -L b both select it.
  string(REPLACE ";" "," labels "${ARGN}")
  gtest_discover_tests(${name} PROPERTIES LABELS "${labels}" DISCOVERY_TIMEOUT 60)
endfunction()

olc_test(test_scalar mdp/test_scalar.cpp mdp)
olc_test(test_json_io mdp/test_json_io.cpp mdp)
olc_test(test_distributions mdp/test_distributions.cpp mdp)
olc_test(test_olc properties/test_olc.cpp properties def:olc)
olc_test(test_olc_check cli/test_olc_check.cpp cli)

# Further suites register themselves in tests/<folder>/*.cmake (one file per
# result or area, so that parallel work never edits the same list).
file(GLOB olc_suite_lists CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/*.cmake)
foreach(list ${olc_suite_lists})
  include(${list})
endforeach()
