# olc_check's report: the olc-report/2 schema on every bundled example in every
# scalar, the reviewed exact fixtures (tests/cli/expected, written only by
# scripts/regenerate-cli-fixtures.sh), and --timeout / progress.
find_package(Python3 COMPONENTS Interpreter)
set(olc_report_tests cli.report_schema cli.report_fixtures cli.run_control)
if(Python3_Interpreter_FOUND)
  add_test(NAME cli.report_schema
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_report_schema.py
                   --olc-check $<TARGET_FILE:olc_check> --schema ${PROJECT_SOURCE_DIR}/docs/olc-report-2.schema.json
                   --examples ${PROJECT_SOURCE_DIR}/examples)
  add_test(NAME cli.report_fixtures
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/cli/compare_fixtures.py
                   --olc-check $<TARGET_FILE:olc_check> --examples ${PROJECT_SOURCE_DIR}/examples
                   --expected ${CMAKE_CURRENT_SOURCE_DIR}/cli/expected)
  add_test(NAME cli.run_control
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_run_control.py
                   --olc-check $<TARGET_FILE:olc_check> --olc-sweep $<TARGET_FILE:olc_sweep>
                   --example ${PROJECT_SOURCE_DIR}/examples/segments.json)
else()
  foreach(test ${olc_report_tests})
    add_test(NAME ${test} COMMAND ${CMAKE_COMMAND} -E echo "python3 (with python3-jsonschema) is needed")
    set_tests_properties(${test} PROPERTIES WILL_FAIL TRUE)
  endforeach()
endif()
set_tests_properties(${olc_report_tests} PROPERTIES LABELS cli)
