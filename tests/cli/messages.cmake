# One-line messages end to end: the chunk-limit advice per tool, names with
# newlines escaped, the parse position once; D* at terminal states and the
# chunk support inclusion (docs/values.md). Every scalar.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME cli.messages
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_messages.py
                   --olc-check $<TARGET_FILE:olc_check> --olc-sweep $<TARGET_FILE:olc_sweep>)
else()
  add_test(NAME cli.messages COMMAND ${CMAKE_COMMAND} -E echo "python3 is needed")
  set_tests_properties(cli.messages PROPERTIES WILL_FAIL TRUE)
endif()
set_tests_properties(cli.messages PROPERTIES LABELS cli TIMEOUT 900)
