# libFuzzer harnesses of the reader and of the whole pipeline, built with
# clang only (cmake -DOLC_FUZZ=ON with CXX=clang++); `ctest -L fuzz` runs each
# for a bounded time from a seed corpus of examples/ (docs/testing.md: how to
# run them longer).
option(OLC_FUZZ "build the libFuzzer harnesses (needs clang)" OFF)
if(OLC_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "OLC_FUZZ needs clang and libFuzzer: configure with CXX=clang++")
  endif()
  set(olc_fuzz_flags -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined)
  # The reader's sources are compiled into the harness, so they are instrumented.
  add_executable(fuzz_reader fuzz/fuzz_reader.cpp ${PROJECT_SOURCE_DIR}/mdp/json_io.cpp
                             ${PROJECT_SOURCE_DIR}/mdp/scalar.cpp)
  target_include_directories(fuzz_reader PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(fuzz_reader PRIVATE Boost::headers nlohmann_json::nlohmann_json
                                            ${MPFR_LIBRARY} ${GMP_LIBRARY})
  target_compile_options(fuzz_reader PRIVATE ${olc_fuzz_flags} -g)
  target_link_options(fuzz_reader PRIVATE ${olc_fuzz_flags})
  # New inputs go to the build tree; examples/ is only read.
  set(olc_fuzz_corpus ${CMAKE_CURRENT_BINARY_DIR}/fuzz_reader_corpus)
  file(MAKE_DIRECTORY ${olc_fuzz_corpus})
  set(OLC_FUZZ_SECONDS 30 CACHE STRING "seconds the fuzz ctest entry runs fuzz_reader")
  add_test(NAME fuzz_reader
           COMMAND fuzz_reader -max_total_time=${OLC_FUZZ_SECONDS} -timeout=10 -rss_limit_mb=2048
                   -dict=${CMAKE_CURRENT_SOURCE_DIR}/fuzz/reader.dict ${olc_fuzz_corpus} ${PROJECT_SOURCE_DIR}/examples)
  set_tests_properties(fuzz_reader PROPERTIES LABELS fuzz TIMEOUT 600)

  # The pipeline: the kernel's own sources compiled into the harness, so that
  # everything it runs is instrumented.
  set(olc_kernel_sources "")
  foreach(layer olc_mdp olc_solvers olc_properties)
    get_target_property(layer_sources ${layer} SOURCES)
    foreach(source ${layer_sources})
      if(NOT IS_ABSOLUTE ${source})
        set(source ${PROJECT_SOURCE_DIR}/${source})
      endif()
      list(APPEND olc_kernel_sources ${source})
    endforeach()
  endforeach()
  # olc_check's analysis entry (check_analysis) too.
  add_executable(fuzz_pipeline fuzz/fuzz_pipeline.cpp ${olc_kernel_sources} ${PROJECT_SOURCE_DIR}/cli/check_report.cpp)
  target_include_directories(fuzz_pipeline PRIVATE ${PROJECT_SOURCE_DIR} ${OLC_GENERATED_INCLUDE_DIR})
  target_link_libraries(fuzz_pipeline PRIVATE Boost::headers nlohmann_json::nlohmann_json olc::mpfr
                                              olc::gmp)
  # Optimised whatever the build type: the analysis at -O0 under ASan runs too few inputs a second.
  target_compile_options(fuzz_pipeline PRIVATE ${olc_fuzz_flags} -g -O1)
  target_link_options(fuzz_pipeline PRIVATE ${olc_fuzz_flags})
  set(olc_fuzz_pipeline_corpus ${CMAKE_CURRENT_BINARY_DIR}/fuzz_pipeline_corpus)
  file(MAKE_DIRECTORY ${olc_fuzz_pipeline_corpus})
  add_test(NAME fuzz_pipeline
           COMMAND fuzz_pipeline -max_total_time=${OLC_FUZZ_SECONDS} -timeout=60 -rss_limit_mb=2048
                   -dict=${CMAKE_CURRENT_SOURCE_DIR}/fuzz/reader.dict ${olc_fuzz_pipeline_corpus}
                   ${PROJECT_SOURCE_DIR}/examples ${CMAKE_CURRENT_SOURCE_DIR}/mdp/good_inputs
                   ${CMAKE_CURRENT_SOURCE_DIR}/mdp/bad_inputs)
  set_tests_properties(fuzz_pipeline PROPERTIES LABELS fuzz TIMEOUT 600)
endif()
