# docs/olc-mdp-1.schema.json agrees with olc_check: a Python check with
# python3-jsonschema (examples/ and good_inputs/ validate, bad_inputs/ do not),
# and the reader's own verdicts on the same files.
olc_test(mdp/test_schema_inputs.cpp schema)
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME schema.olc_mdp_1_agrees_with_olc_check
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/mdp/check_schema.py
                   ${PROJECT_SOURCE_DIR}/docs/olc-mdp-1.schema.json
                   --valid ${PROJECT_SOURCE_DIR}/examples ${CMAKE_CURRENT_SOURCE_DIR}/mdp/good_inputs
                   --invalid ${CMAKE_CURRENT_SOURCE_DIR}/mdp/bad_inputs)
else()
  add_test(NAME schema.olc_mdp_1_agrees_with_olc_check
           COMMAND ${CMAKE_COMMAND} -E echo "python3 with python3-jsonschema is needed (scripts/bootstrap.sh)")
  set_tests_properties(schema.olc_mdp_1_agrees_with_olc_check PROPERTIES WILL_FAIL TRUE)
endif()
set_tests_properties(schema.olc_mdp_1_agrees_with_olc_check PROPERTIES LABELS schema)
