# Run a command that writes CSV and count its rows.
#
#   cmake -DROWS=N [-DFIELDS=F] [-DHEADER=RE] -P csv_rows.cmake -- COMMAND [ARG...]
#
# The command must exit 0 and print a header line (matching the CMake regex
# HEADER when given) followed by exactly N data rows, each with F
# comma-separated fields when FIELDS is given (empty fields count).  When the
# output is in sections ("# NAME" before each table), the first table counts.
if(NOT DEFINED ROWS)
  message(FATAL_ERROR "csv_rows.cmake: ROWS (the expected number of data rows) is not set")
endif()

include(${CMAKE_CURRENT_LIST_DIR}/run_command.cmake)

execute_process(COMMAND ${cmd}
  RESULT_VARIABLE code
  OUTPUT_VARIABLE out
  ERROR_VARIABLE err)
string(REPLACE ";" " " cmd_text "${cmd}")
set(report "command: ${cmd_text}\nexit status: ${code}\n--- stdout ---\n${out}\n--- stderr ---\n${err}")
if(NOT "${code}" STREQUAL "0")
  message(FATAL_ERROR "expected exit status 0\n${report}")
endif()
if(NOT out MATCHES "\n$")
  message(FATAL_ERROR "the output does not end with a newline\n${report}")
endif()
if(out MATCHES ";")
  message(FATAL_ERROR "the output holds a ';' (not CSV as expected)\n${report}")
endif()
string(REGEX REPLACE "\n$" "" body "${out}")
# CSV in sections ("# NAME" line, table, blank line): the first table only
if(body MATCHES "^# [^\n]*\n")
  string(REGEX REPLACE "^# [^\n]*\n" "" body "${body}")
  string(FIND "${body}" "\n\n" blank)
  if(blank GREATER -1)
    string(SUBSTRING "${body}" 0 ${blank} body)
  endif()
endif()
string(REPLACE "\n" ";" lines "${body}")
list(LENGTH lines nlines)
if(nlines LESS 1)
  message(FATAL_ERROR "no header line\n${report}")
endif()
list(GET lines 0 header)
if(DEFINED HEADER AND NOT "${HEADER}" STREQUAL "" AND NOT header MATCHES "${HEADER}")
  message(FATAL_ERROR "header \"${header}\" does not match \"${HEADER}\"\n${report}")
endif()
math(EXPR nrows "${nlines} - 1")
if(NOT nrows EQUAL ROWS)
  message(FATAL_ERROR "expected ${ROWS} data rows, got ${nrows}\n${report}")
endif()
if(DEFINED FIELDS AND NOT "${FIELDS}" STREQUAL "")
  set(k 0)
  foreach(line IN LISTS lines)
    string(REGEX MATCHALL "," commas "${line}")
    list(LENGTH commas ncommas)
    math(EXPR nfields "${ncommas} + 1")
    if(NOT nfields EQUAL FIELDS)
      message(FATAL_ERROR "line ${k} has ${nfields} fields, expected ${FIELDS}: \"${line}\"\n${report}")
    endif()
    math(EXPR k "${k} + 1")
  endforeach()
endif()
message(STATUS "ok: ${nrows} data rows")
