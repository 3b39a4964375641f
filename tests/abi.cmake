# ABI of libhunting.so against the committed baseline abi/libhunting-<version>.abi
# (tools/abi-check.sh; abidw/abidiff from abigail-tools).  Registered only when
# both tools are installed.  The script exits 77 (shown as skipped) when no
# baseline is committed.  In a build without -g (Release) only ELF symbols are
# compared; RelWithDebInfo/Debug builds compare types and enums as well.

find_program(HUNTING_ABIDW abidw)
find_program(HUNTING_ABIDIFF abidiff)
mark_as_advanced(HUNTING_ABIDW HUNTING_ABIDIFF)
find_program(HUNTING_SH sh)
mark_as_advanced(HUNTING_SH)

get_target_property(_hunting_type hunting TYPE)
if(NOT _hunting_type STREQUAL "SHARED_LIBRARY")
  message(STATUS "abi_baseline test: skipped (static-only build: no libhunting.so)")
elseif(HUNTING_ABIDW AND HUNTING_ABIDIFF AND HUNTING_SH)
  add_test(NAME abi_baseline
    COMMAND ${CMAKE_COMMAND} -E env "ABIDW=${HUNTING_ABIDW}" "ABIDIFF=${HUNTING_ABIDIFF}"
            ${HUNTING_SH} "${PROJECT_SOURCE_DIR}/tools/abi-check.sh" --lib "$<TARGET_FILE:hunting>")
  set_tests_properties(abi_baseline PROPERTIES LABELS "abi" SKIP_RETURN_CODE 77 TIMEOUT 300)
else()
  message(STATUS "abi_baseline test: skipped (abidw/abidiff not found; Debian: abigail-tools)")
endif()
unset(_hunting_type)

# The gate's verdict on canned abidiff reports (no abigail-tools needed).
if(HUNTING_SH)
  add_test(NAME abi_gate
    COMMAND ${CMAKE_COMMAND} "-DSH=${HUNTING_SH}"
            "-DSCRIPT=${PROJECT_SOURCE_DIR}/tools/abi-check.sh"
            "-DDIR=${CMAKE_CURRENT_SOURCE_DIR}/abi_gate"
            "-DWORK=${CMAKE_CURRENT_BINARY_DIR}/abi_gate"
            -P "${CMAKE_CURRENT_SOURCE_DIR}/abi_gate/run.cmake")
  set_tests_properties(abi_gate PROPERTIES LABELS "abi" TIMEOUT 60)
endif()
