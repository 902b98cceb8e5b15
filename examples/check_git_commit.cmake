# ctest git_commit_header: cmake/git_commit.cmake (SCRIPT) writes the commit of the
# checkout SOURCE_DIR as git itself reports it, "unknown" for a folder that is not the top
# of a checkout, and leaves the header untouched when nothing changed (so the one unit
# that includes it is not recompiled at every build).
cmake_minimum_required(VERSION 3.20)
file(REMOVE_RECURSE ${OUT})
file(MAKE_DIRECTORY ${OUT}/not_a_checkout)

function(commit_of dir header out)
  execute_process(COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${dir} -DOUTPUT=${header} -P ${SCRIPT} RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "git_commit.cmake on ${dir}: exit status ${rc}\n${err}")
  endif()
  file(STRINGS ${header} line REGEX "#define BEAMDEM_GIT_COMMIT")
  if(NOT line MATCHES "^#define BEAMDEM_GIT_COMMIT \"([^\"]*)\"$")
    message(FATAL_ERROR "${header}: no BEAMDEM_GIT_COMMIT line: ${line}")
  endif()
  set(${out} "${CMAKE_MATCH_1}" PARENT_SCOPE)
endfunction()

commit_of(${OUT}/not_a_checkout ${OUT}/outside.hpp c)
if(NOT c STREQUAL "unknown")
  message(FATAL_ERROR "outside a checkout: '${c}', expected 'unknown'")
endif()

find_program(GIT git)
execute_process(COMMAND ${GIT} -C ${SOURCE_DIR} rev-parse HEAD RESULT_VARIABLE rc OUTPUT_VARIABLE head
                OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
commit_of(${SOURCE_DIR} ${OUT}/inside.hpp c)
if(GIT AND rc EQUAL 0)
  if(NOT c MATCHES "^${head}(-dirty)?$")
    message(FATAL_ERROR "in the checkout: '${c}', git rev-parse HEAD says ${head}")
  endif()
elseif(NOT c STREQUAL "unknown")
  message(FATAL_ERROR "${SOURCE_DIR} is no checkout here, yet the header says '${c}'")
endif()

# a second run with nothing changed must not rewrite the header
file(TIMESTAMP ${OUT}/inside.hpp t1 "%s")
execute_process(COMMAND ${CMAKE_COMMAND} -E sleep 1.1)
commit_of(${SOURCE_DIR} ${OUT}/inside.hpp c2)
file(TIMESTAMP ${OUT}/inside.hpp t2 "%s")
if(NOT t1 STREQUAL t2 OR NOT c STREQUAL c2)
  message(FATAL_ERROR "the header was rewritten with nothing changed (${t1} -> ${t2}, '${c}' -> '${c2}')")
endif()
message(STATUS "git_commit.cmake: '${c}' in the checkout, 'unknown' outside")
