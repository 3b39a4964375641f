# Coverage of tests/test_null.c (tests/null.cmake), run with cmake -P: every
# function declared HUNTING_API in the public headers must be called in
# test_null.c, so that a new public function cannot skip the NULL-argument
# check (API1.md: NULL handle or required pointer -> HUNTING_ENULL).
# Variables: HEADERS_DIR, TEST_SOURCE.
cmake_minimum_required(VERSION 3.16)
foreach(var HEADERS_DIR TEST_SOURCE)
  if(NOT ${var})
    message(FATAL_ERROR "null/coverage.cmake: ${var} is not set")
  endif()
endforeach()

file(READ "${TEST_SOURCE}" test)
file(GLOB headers "${HEADERS_DIR}/*.h")
set(missing "")
set(count 0)
foreach(h IN LISTS headers)
  file(READ "${h}" text)
  # comments out (they may mention HUNTING_API), then the declarations
  string(REGEX REPLACE "/\\*([^*]|\\*+[^*/])*\\*+/" " " text "${text}")
  string(REGEX REPLACE "\\\\\n" " " text "${text}")              # line continuations
  string(REGEX REPLACE "(^|\n)[ \t]*#[^\n]*" "\\1" text "${text}") # preprocessor lines
  string(REGEX MATCHALL "HUNTING_API[^;(){}]+\\(" decls "${text}")
  foreach(d IN LISTS decls)
    if(NOT d MATCHES "([A-Za-z_][A-Za-z0-9_]*)[ \t\r\n]*\\($")
      message(FATAL_ERROR "cannot parse declaration '${d}' in ${h}")
    endif()
    set(fn "${CMAKE_MATCH_1}")
    math(EXPR count "${count} + 1")
    if(NOT test MATCHES "[^A-Za-z0-9_]${fn}\\(")
      get_filename_component(hname "${h}" NAME)
      list(APPEND missing "${fn} (${hname})")
    endif()
  endforeach()
endforeach()
if(count EQUAL 0)
  message(FATAL_ERROR "no HUNTING_API declaration found in ${HEADERS_DIR}")
endif()
if(missing)
  list(JOIN missing "\n  " text)
  message(FATAL_ERROR "public functions without a NULL-argument check in "
                      "${TEST_SOURCE}:\n  ${text}")
endif()
message(STATUS "all ${count} public functions are called in ${TEST_SOURCE}")
