# Check that a command exits 0 and prints valid JSON, by piping its output
# into `python3 -m json.tool`.
#
#   cmake -DPYTHON=/path/to/python3 -P json_check.cmake -- COMMAND [ARG...]
if(NOT PYTHON)
  message(FATAL_ERROR "json_check.cmake: PYTHON is not set")
endif()

include(${CMAKE_CURRENT_LIST_DIR}/run_command.cmake)

# Two COMMANDs: a pipeline, the first one's stdout into the second one.
execute_process(COMMAND ${cmd}
  COMMAND ${PYTHON} -m json.tool
  RESULTS_VARIABLE codes
  OUTPUT_VARIABLE out
  ERROR_VARIABLE err)

string(REPLACE ";" " " cmd_text "${cmd}")
list(GET codes 0 tool_code)
list(GET codes 1 json_code)
if(NOT "${tool_code}" STREQUAL "0")
  message(FATAL_ERROR "${cmd_text}: exit status ${tool_code}\n${err}")
endif()
if(NOT "${json_code}" STREQUAL "0")
  message(FATAL_ERROR "${cmd_text}: output is not valid JSON (json.tool: ${json_code})\n${err}")
endif()
message(STATUS "ok: valid JSON")
