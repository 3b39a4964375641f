# The Python package (python/): its pytest suite as one test, "python",
# against this build's shared library (HUNTING_LIBRARY) and CLI (HUNTING_CLI,
# for the bit-equality tests).  Release builds only in practice: a library
# built with the sanitizers cannot be loaded into an uninstrumented Python,
# so the test is not registered under HUNTING_SANITIZE or HUNTING_TSAN, nor
# without the shared library.  The interpreter is the first of
# HUNTING_PYTHON, python3 on PATH and /usr/bin/python3 that has numpy and
# pytest (Debian python3-numpy, python3-pytest; matplotlib for the plot
# tests); without one the test is registered and reports itself skipped.
if(HUNTING_SANITIZE OR HUNTING_TSAN OR NOT TARGET hunting OR NOT TARGET hunting_cli)
  return()
endif()
get_target_property(_hunting_type hunting TYPE)
if(NOT _hunting_type STREQUAL "SHARED_LIBRARY")
  return()
endif()

set(HUNTING_PYTHON "" CACHE FILEPATH "Python interpreter for the python test (empty: search)")
mark_as_advanced(HUNTING_PYTHON)
find_program(_hunting_py_path NAMES python3)
mark_as_advanced(_hunting_py_path)
set(_hunting_py "")
foreach(cand ${HUNTING_PYTHON} ${_hunting_py_path} /usr/bin/python3)
  if(cand AND EXISTS "${cand}")
    execute_process(COMMAND "${cand}" -c "import numpy, pytest"
                    RESULT_VARIABLE _rc OUTPUT_QUIET ERROR_QUIET)
    if(_rc EQUAL 0)
      set(_hunting_py "${cand}")
      break()
    endif()
  endif()
endforeach()

if(_hunting_py STREQUAL "")
  message(STATUS "python test: no python3 with numpy and pytest; it will be skipped")
  add_test(NAME python COMMAND ${CMAKE_COMMAND} -E echo
           "SKIPPED: no python3 with numpy and pytest (Debian python3-numpy python3-pytest)")
  set_tests_properties(python PROPERTIES SKIP_REGULAR_EXPRESSION "SKIPPED: " LABELS python)
else()
  message(STATUS "python test: ${_hunting_py}")
  add_test(NAME python
           COMMAND "${_hunting_py}" -B -m pytest -q -p no:cacheprovider tests
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}/python)
  set_tests_properties(python PROPERTIES
    LABELS python TIMEOUT 180
    ENVIRONMENT "HUNTING_LIBRARY=$<TARGET_FILE:hunting>;HUNTING_CLI=$<TARGET_FILE:hunting_cli>;MPLBACKEND=Agg;PYTHONDONTWRITEBYTECODE=1;OPENBLAS_NUM_THREADS=1")
endif()
unset(_hunting_py)
unset(_hunting_type)
