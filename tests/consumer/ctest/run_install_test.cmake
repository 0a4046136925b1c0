# cmake -P script of the ctest entry install_consumer (tests/consumer/install.cmake):
# 1. cmake --install OLC_BUILD_DIR --prefix WORK_DIR/prefix;
# 2. the installed package must not refer to the source or the build tree;
# 3. tests/consumer configured with CMAKE_PREFIX_PATH=WORK_DIR/prefix must take
#    olc from there, build, and print "N states (olc OLC_VERSION ..." for
#    examples/components.json, N its number of states, with V* checked;
# 4. with PYTHON and PYTHON_DIR (the Python module is built): the installed
#    package olc imports from WORK_DIR/prefix/PYTHON_DIR and analyses the example.
foreach(var OLC_BUILD_DIR OLC_SOURCE_DIR OLC_VERSION WORK_DIR GENERATOR CXX_COMPILER)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "run_install_test.cmake: -D${var}=... is required")
  endif()
endforeach()
set(prefix ${WORK_DIR}/prefix)
set(build ${WORK_DIR}/build)
set(example ${OLC_SOURCE_DIR}/examples/components.json)
file(REMOVE_RECURSE ${WORK_DIR})

function(step what)
  string(TIMESTAMP start %s)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc)
  string(TIMESTAMP end %s)
  math(EXPR seconds "${end} - ${start}")
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} failed (${rc}): ${ARGN}")
  endif()
  message(STATUS "${what}: ${seconds} s")
endfunction()

set(config_args)
if(CONFIG)
  set(config_args --config ${CONFIG})
endif()
step("install" ${CMAKE_COMMAND} --install ${OLC_BUILD_DIR} --prefix ${prefix} ${config_args})

file(GLOB_RECURSE package_files ${prefix}/*/olcTargets*.cmake ${prefix}/*/olcConfig*.cmake)
if(NOT package_files)
  message(FATAL_ERROR "no olcTargets.cmake / olcConfig.cmake under ${prefix}")
endif()
foreach(file ${package_files})
  file(READ ${file} text)
  foreach(tree ${OLC_SOURCE_DIR} ${OLC_BUILD_DIR})
    string(FIND "${text}" "${tree}" at)
    if(at GREATER -1)
      message(FATAL_ERROR "${file} refers to ${tree}: the installed package is not relocatable")
    endif()
  endforeach()
endforeach()

step("configure the consumer" ${CMAKE_COMMAND} -S ${OLC_SOURCE_DIR}/tests/consumer -B ${build} -G ${GENERATOR}
     -DCMAKE_CXX_COMPILER=${CXX_COMPILER} "-DCMAKE_CXX_FLAGS=${CXX_FLAGS}"
     "-DCMAKE_EXE_LINKER_FLAGS=${EXE_LINKER_FLAGS}" -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF)
file(STRINGS ${build}/CMakeCache.txt olc_dir REGEX "^olc_DIR:")
string(REGEX REPLACE "^olc_DIR:[A-Z]*=" "" olc_dir "${olc_dir}")
string(FIND "${olc_dir}" "${prefix}/" at)
if(NOT at EQUAL 0)
  message(FATAL_ERROR "the consumer found olc in '${olc_dir}', not in ${prefix}")
endif()
step("build the consumer" ${CMAKE_COMMAND} --build ${build} ${config_args})

find_program(consumer olc_consumer PATHS ${build} ${build}/${CONFIG} NO_DEFAULT_PATH REQUIRED)
execute_process(COMMAND ${consumer} ${example} RESULT_VARIABLE rc OUTPUT_VARIABLE out)
message("${out}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "olc_consumer ${example} exited with ${rc}")
endif()
file(READ ${example} json)
string(JSON states LENGTH "${json}" states)
string(REPLACE "." "\\." version_regex "${OLC_VERSION}")
if(NOT out MATCHES "^${states} states \\(olc ${version_regex} \\(commit [^)]+\\)\\)\n")
  message(FATAL_ERROR "olc_consumer's first line should be '${states} states (olc ${OLC_VERSION} (commit ...))'")
endif()
string(REGEX MATCHALL "\nV\\*\\([^)]+\\) = -?[0-9]+(/[0-9]+)?" values "${out}")
list(LENGTH values printed)
if(NOT printed EQUAL states)
  message(FATAL_ERROR "olc_consumer printed ${printed} exact values V*(s), expected ${states}")
endif()

if(DEFINED PYTHON AND DEFINED PYTHON_DIR)
  step("import the installed Python module" ${CMAKE_COMMAND} -E env PYTHONPATH=${prefix}/${PYTHON_DIR}
       PYTHONDONTWRITEBYTECODE=1 ${PYTHON} -c
       "import olc, sys; assert olc.__file__.startswith(sys.argv[1]), olc.__file__; r = olc.load(sys.argv[2]).analyse(); assert len(r.per_state('V_star')) == ${states}"
       ${prefix} ${example})
endif()
