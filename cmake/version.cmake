# Writes ${OLC_GENERATED_INCLUDE_DIR}/olc/version.hpp and version.cpp: the project version and
# the commit `git describe --always --dirty` gives when the source is a git
# checkout ("unknown" otherwise, e.g. from a tarball). Computed when CMake
# configures (scripts/bootstrap.sh configures on every run), so a commit made
# since shows after the next configure.
set(OLC_GENERATED_INCLUDE_DIR ${PROJECT_BINARY_DIR}/generated)
set(OLC_GIT_COMMIT "unknown")
if(EXISTS ${PROJECT_SOURCE_DIR}/.git)  # a directory, or a file in a git worktree
  find_package(Git QUIET)
  if(GIT_FOUND)
    execute_process(COMMAND ${GIT_EXECUTABLE} describe --always --dirty
                    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                    RESULT_VARIABLE olc_git_result
                    OUTPUT_VARIABLE olc_git_describe
                    OUTPUT_STRIP_TRAILING_WHITESPACE
                    ERROR_QUIET)
    if(olc_git_result EQUAL 0 AND NOT olc_git_describe STREQUAL "")
      set(OLC_GIT_COMMIT ${olc_git_describe})
    endif()
  endif()
endif()
message(STATUS "olc ${PROJECT_VERSION} (commit ${OLC_GIT_COMMIT})")
configure_file(${CMAKE_CURRENT_LIST_DIR}/version.hpp.in ${OLC_GENERATED_INCLUDE_DIR}/olc/version.hpp @ONLY)
# The commit goes into a .cpp of its own (compiled into olc_mdp): configure_file
# rewrites it only when the commit changed, and then only it recompiles.
configure_file(${CMAKE_CURRENT_LIST_DIR}/version.cpp.in ${OLC_GENERATED_INCLUDE_DIR}/olc/version.cpp @ONLY)
