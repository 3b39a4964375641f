# Run a command and check its exact exit status and, optionally, its output.
#
#   cmake -DEXPECT=CODE [-DSTDOUT_REGEX=RE] [-DSTDERR_REGEX=RE] [-DSTDERR_EMPTY=1]
#         -P expect_exit.cmake -- COMMAND [ARG...]
#
# (ctest's WILL_FAIL only checks for "non-zero", and PASS_REGULAR_EXPRESSION
# ignores the exit status, so the CLI tests use this script instead.)
# The regular expressions are CMake regexes; '.' also matches newlines and
# '^' anchors at the start of the whole output.
if(NOT DEFINED EXPECT)
  message(FATAL_ERROR "expect_exit.cmake: EXPECT (the expected exit code) is not set")
endif()

include(${CMAKE_CURRENT_LIST_DIR}/run_command.cmake)

execute_process(COMMAND ${cmd}
  RESULT_VARIABLE code
  OUTPUT_VARIABLE out
  ERROR_VARIABLE err)

string(REPLACE ";" " " cmd_text "${cmd}")
set(report "command: ${cmd_text}\nexit status: ${code}\n--- stdout ---\n${out}\n--- stderr ---\n${err}")

if(NOT "${code}" STREQUAL "${EXPECT}")
  message(FATAL_ERROR "expected exit status ${EXPECT}\n${report}")
endif()
if(DEFINED STDOUT_REGEX AND NOT "${STDOUT_REGEX}" STREQUAL "")
  if(NOT "${out}" MATCHES "${STDOUT_REGEX}")
    message(FATAL_ERROR "stdout does not match \"${STDOUT_REGEX}\"\n${report}")
  endif()
endif()
if(DEFINED STDERR_REGEX AND NOT "${STDERR_REGEX}" STREQUAL "")
  if(NOT "${err}" MATCHES "${STDERR_REGEX}")
    message(FATAL_ERROR "stderr does not match \"${STDERR_REGEX}\"\n${report}")
  endif()
endif()
if(STDERR_EMPTY AND NOT "${err}" STREQUAL "")
  message(FATAL_ERROR "stderr is not empty\n${report}")
endif()
message(STATUS "ok: exit status ${code}")
