# Shared by the CLI checkers (include()d by each): collect the command given
# after "--" on the `cmake -P CHECKER.cmake -- COMMAND [ARG...]` line into
# the list `cmd`; stop with an error naming the checker when there is none.
get_filename_component(run_command_checker "${CMAKE_PARENT_LIST_FILE}" NAME)

set(cmd)
set(after_separator FALSE)
math(EXPR last_arg "${CMAKE_ARGC} - 1")
foreach(i RANGE ${last_arg})
  if(after_separator)
    list(APPEND cmd "${CMAKE_ARGV${i}}")
  elseif("${CMAKE_ARGV${i}}" STREQUAL "--")
    set(after_separator TRUE)
  endif()
endforeach()
if(NOT cmd)
  message(FATAL_ERROR "${run_command_checker}: no command after --")
endif()
