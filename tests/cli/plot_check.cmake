# Run a command that writes an SVG file and check the file.
#
#   cmake -DFILE=OUT.svg [-DXMLLINT=/path/to/xmllint] -P plot_check.cmake -- COMMAND [ARG...]
#
# The command must exit 0 and leave FILE holding an SVG document (an <svg
# element, closed, with at least one path); when XMLLINT is given the file
# must also be well-formed XML (xmllint --noout).
if(NOT FILE)
  message(FATAL_ERROR "plot_check.cmake: FILE is not set")
endif()

include(${CMAKE_CURRENT_LIST_DIR}/run_command.cmake)

file(REMOVE "${FILE}")
execute_process(COMMAND ${cmd}
  RESULT_VARIABLE code
  OUTPUT_VARIABLE out
  ERROR_VARIABLE err)
string(REPLACE ";" " " cmd_text "${cmd}")
if(NOT "${code}" STREQUAL "0")
  message(FATAL_ERROR "${cmd_text}: exit status ${code}\n--- stderr ---\n${err}")
endif()
if(NOT EXISTS "${FILE}")
  message(FATAL_ERROR "${cmd_text}: ${FILE} was not written")
endif()
file(READ "${FILE}" svg)
if(NOT svg MATCHES "<svg[^>]*xmlns=\"http://www.w3.org/2000/svg\"")
  message(FATAL_ERROR "${FILE}: no <svg> element")
endif()
if(NOT svg MATCHES "<path[^>]* d=\"M" OR NOT svg MATCHES "</svg>\n$")
  message(FATAL_ERROR "${FILE}: no path, or the document is not closed")
endif()
if(XMLLINT)
  execute_process(COMMAND ${XMLLINT} --noout "${FILE}"
    RESULT_VARIABLE xcode
    ERROR_VARIABLE xerr)
  if(NOT "${xcode}" STREQUAL "0")
    message(FATAL_ERROR "${FILE}: not well-formed XML (xmllint: ${xcode})\n${xerr}")
  endif()
  message(STATUS "ok: ${FILE} is well-formed SVG")
else()
  message(STATUS "ok: ${FILE} looks like SVG (xmllint not found: well-formedness not checked)")
endif()
