include(GoogleTest)

# The suites are checks around kernel calls, and the kernel is optimised in its
# libraries: at -O1 a suite compiles in 55-65% of the CPU time of -O3 and runs
# as fast (measured on test_thm_optvar, test_thm_compare, test_reference).
add_compile_options($<$<CONFIG:Release>:-O1>)
set(OLC_TEST_UNITY_BATCH 0 CACHE STRING "Suite files per unity translation unit (OLC_UNITY_BUILD; 0: a whole folder)")

# One GoogleTest executable per tests/ folder (test_mdp, test_solvers, ...),
# so that a folder's suite files can share unity translation units and one
# precompiled header. Each suite file keeps its own ctest entries and labels:
# its tests are discovered through a GoogleTest filter on the suites it
# defines.
#
# olc_test_target(VAR SOURCE): adds SOURCE (tests/FOLDER/...) to its folder's
# executable, created on first use, sets VAR to that target's name and
# VAR_filter to SOURCE's filter.
function(olc_test_target var source)
  string(REGEX REPLACE "/.*" "" folder "${source}")
  set(target test_${folder})
  if(NOT TARGET ${target})
    add_executable(${target} ${source} ${CMAKE_CURRENT_SOURCE_DIR}/support/main.cpp)
    target_link_libraries(${target} PRIVATE olc_kernel GTest::gtest)
    target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    target_compile_definitions(${target} PRIVATE OLC_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                 OLC_CHECK_BINARY="$<TARGET_FILE:olc_check>")
    # The executables share one precompiled header set (the kernel's, plus
    # GoogleTest): the first compiles it, the others reuse it.
    if(OLC_PRECOMPILED_HEADERS)
      get_property(first GLOBAL PROPERTY olc_first_test_target)
      if(NOT first)
        set_property(GLOBAL PROPERTY olc_first_test_target ${target})
        target_precompile_headers(${target} PRIVATE ${OLC_PRECOMPILED_HEADER_LIST} <gtest/gtest.h>)
      else()
        target_precompile_headers(${target} REUSE_FROM ${first})
      endif()
    endif()
    # A one-shot build (OLC_UNITY_BUILD) compiles a folder's suite files as
    # one unity translation unit (OLC_TEST_UNITY_BATCH=0; N: N files per
    # unit). So that their names never meet, each suite file keeps its
    # helpers and tests in a namespace named after the file.
    if(OLC_UNITY_BUILD)
      set_target_properties(${target} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE ${OLC_TEST_UNITY_BATCH})
    endif()
    if(folder STREQUAL "cli")  # only the command-line suites run the binaries
      add_dependencies(${target} olc_check olc_sweep)
      target_link_libraries(${target} PRIVATE olc_reports)
      target_compile_definitions(${target} PRIVATE OLC_SWEEP_BINARY="$<TARGET_FILE:olc_sweep>")
    endif()
  else()
    target_sources(${target} PRIVATE ${source})
  endif()
  # Which executable holds which suite file (scripts/mutate.sh reads it).
  olc_suite_filter(filter ${source})
  get_filename_component(stem ${source} NAME_WE)
  file(APPEND ${CMAKE_CURRENT_BINARY_DIR}/suite_files.tsv "${stem}\t${target}\t${filter}\n")
  set(${var} ${target} PARENT_SCOPE)
  set(${var}_filter "${filter}" PARENT_SCOPE)
endfunction()

# olc_suite_filter(VAR SOURCE): a GoogleTest filter selecting exactly the test
# suites SOURCE defines (plain, typed and value-parameterised).
function(olc_suite_filter var source)
  file(READ ${CMAKE_CURRENT_SOURCE_DIR}/${source} text)
  string(REGEX MATCHALL "\n[ \t]*(TEST|TEST_F|TEST_P|TYPED_TEST|TYPED_TEST_P)\\([ \t\n]*[A-Za-z_0-9]+" heads "${text}")
  set(patterns)
  foreach(head ${heads})
    string(REGEX REPLACE ".*\\([ \t\n]*" "" suite "${head}")
    list(APPEND patterns "${suite}.*" "${suite}/*" "*/${suite}.*" "*/${suite}/*")
  endforeach()
  list(REMOVE_DUPLICATES patterns)
  if(NOT patterns)
    message(FATAL_ERROR "${source} defines no test suite")
  endif()
  list(JOIN patterns ":" filter)
  set(${var} "${filter}" PARENT_SCOPE)
endfunction()

# olc_test(SOURCE LABELS...): a suite file, its tests discovered by ctest and
# labelled (ctest -L LABEL runs one result alone).
function(olc_test source)
  olc_test_target(target ${source})
  # gtest_discover_tests (CMake 3.25) cannot pass a list of labels, so several
  # labels become one "a,b" label; ctest -L takes a regular expression, so
  # ctest -L a and ctest -L b both select it.
  string(REPLACE ";" "," labels "${ARGN}")
  gtest_discover_tests(${target} TEST_FILTER "${target_filter}" PROPERTIES LABELS "${labels}" DISCOVERY_TIMEOUT 60)
endfunction()

file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/suite_files.tsv "")
olc_test(mdp/test_scalar.cpp mdp)
olc_test(mdp/test_json_io.cpp mdp)
olc_test(mdp/test_distributions.cpp mdp)
olc_test(properties/test_olc.cpp properties def:olc)
olc_test(cli/test_olc_check.cpp cli)

# Further suites register themselves in tests/<folder>/*.cmake (one file per
# result or area, so that parallel work never edits the same list).
file(GLOB olc_suite_lists CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/*.cmake)
foreach(list ${olc_suite_lists})
  include(${list})
endforeach()
