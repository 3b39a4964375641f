# hunting_cli_add_test(NAME EXPECTED_STATUS [STDOUT re] [STDERR re] ARGS arg...)
#
# Adds the ctest cli_NAME: tests/cli/expect_exit.cmake runs the built
# `hunting` with ARGS, checks the exact exit status and matches stdout /
# stderr against the CMake regular expressions.  Included by every tests/cli*.cmake
# module that adds CLI tests, so none depends on the order the modules are
# globbed in.
include_guard(GLOBAL)

set(HUNTING_CLI_EXPECT_EXIT ${CMAKE_CURRENT_LIST_DIR}/expect_exit.cmake CACHE INTERNAL
    "the checker run by hunting_cli_add_test")

function(hunting_cli_add_test name expect)
  cmake_parse_arguments(T "" "STDOUT;STDERR" "ARGS" ${ARGN})
  add_test(NAME cli_${name}
    COMMAND ${CMAKE_COMMAND} -DEXPECT=${expect}
            "-DSTDOUT_REGEX=${T_STDOUT}" "-DSTDERR_REGEX=${T_STDERR}"
            -P ${HUNTING_CLI_EXPECT_EXIT}
            -- $<TARGET_FILE:hunting_cli> ${T_ARGS})
  set_tests_properties(cli_${name} PROPERTIES TIMEOUT 60 LABELS cli)
endfunction()

# hunting_cli_add_json_check(NAME EXPECTED_STATUS CHECKS expr... ARGS arg...)
#
# Adds cli_NAME: tests/cli/json_expect.py runs the tool with ARGS, parses its
# JSON output and evaluates each Python expression over the document `d`
# (every one must be true).  Needs python3 (skipped without it).
find_program(HUNTING_PYTHON3 NAMES python3)
set(HUNTING_CLI_JSON_EXPECT ${CMAKE_CURRENT_LIST_DIR}/json_expect.py CACHE INTERNAL
    "the JSON checker run by hunting_cli_add_json_check")
function(hunting_cli_add_json_check name expect)
  cmake_parse_arguments(T "" "" "CHECKS;ARGS" ${ARGN})
  if(NOT HUNTING_PYTHON3)
    return()
  endif()
  add_test(NAME cli_${name}
    COMMAND ${HUNTING_PYTHON3} ${HUNTING_CLI_JSON_EXPECT} ${expect}
            ${T_CHECKS} -- $<TARGET_FILE:hunting_cli> ${T_ARGS})
  set_tests_properties(cli_${name} PROPERTIES TIMEOUT 60 LABELS cli)
endfunction()
