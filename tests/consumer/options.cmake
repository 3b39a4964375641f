# Driver of the consumer_options test (tests/consumer_options.cmake), run with
# cmake -P: compile tests/consumer/options.c against the INSTALLED libhunting
# (the consumer_install prefix) with pkg-config and run it.
# Variables: PREFIX, PCDIR, SOURCE_DIR, WORK_DIR, C_COMPILER, PKG_CONFIG,
# EXTRA_FLAGS, LIBDIR.
# PCDIR is empty in a first configure (cmake/install.cmake defines
# HUNTING_INSTALL_PKGCONFIGDIR after tests/): the default then, as in run.cmake.
if(NOT PCDIR AND LIBDIR)
  set(PCDIR "${LIBDIR}/pkgconfig")
endif()
foreach(var PREFIX PCDIR SOURCE_DIR WORK_DIR C_COMPILER PKG_CONFIG LIBDIR)
  if(NOT DEFINED ${var} OR "${${var}}" STREQUAL "")
    message(FATAL_ERROR "options.cmake: ${var} is not set")
  endif()
endforeach()
separate_arguments(extra_flags UNIX_COMMAND "${EXTRA_FLAGS}")
set(ENV{PKG_CONFIG_PATH} "${PREFIX}/${PCDIR}")
foreach(what cflags libs)
  execute_process(COMMAND "${PKG_CONFIG}" --${what} hunting RESULT_VARIABLE rc
                  OUTPUT_VARIABLE ${what} OUTPUT_STRIP_TRAILING_WHITESPACE)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "pkg-config --${what} hunting failed")
  endif()
  separate_arguments(${what} UNIX_COMMAND "${${what}}")
endforeach()
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")
execute_process(COMMAND "${C_COMPILER}" -std=c99 -pedantic -Wall -Wextra -Werror ${extra_flags}
                        ${cflags} "${SOURCE_DIR}/options.c" -o "${WORK_DIR}/options_c" ${libs} -lm
                        "-Wl,-rpath,${PREFIX}/${LIBDIR}"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "compiling options.c failed:\n${out}${err}")
endif()
execute_process(COMMAND "${WORK_DIR}/options_c" RESULT_VARIABLE rc OUTPUT_VARIABLE out
                ERROR_VARIABLE err)
message("${out}${err}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "options_c exited with ${rc}")
endif()
string(FIND "${out}" "options consumer OK" at)
if(at LESS 0)
  message(FATAL_ERROR "options_c did not report success")
endif()
