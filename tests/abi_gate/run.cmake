# tests/abi_gate.cmake: the verdict of tools/abi-check.sh on canned abidiff
# reports (fake abidw/abidiff), so the gate's rules are tested without
# abigail-tools: an added function passes only under a node the baseline does
# not have; a removed function, a changed signature and a changed enumerator
# value fail.  Variables: SH, SCRIPT (abi-check.sh), DIR (this folder), WORK.
foreach(var SH SCRIPT DIR WORK)
  if(NOT ${var})
    message(FATAL_ERROR "abi_gate: ${var} is not set")
  endif()
endforeach()
file(MAKE_DIRECTORY "${WORK}/abi")
file(WRITE "${WORK}/baseline.abi" "<abi-corpus><elf-symbol name='hunting_strerror' version='HUNTING_1.0'/></abi-corpus>\n")
file(WRITE "${WORK}/libhunting.so" "not an ELF file: the fake abidw does not read it\n")
set(problems "")
foreach(case "added-new-node;0;0" "added-old-node;4;1" "added-unlisted;4;1" "removed;12;1" "changed;4;1" "enum-value;4;1")
  list(GET case 0 name)
  list(GET case 1 abidiff_rc)
  list(GET case 2 expected)
  execute_process(
    COMMAND "${CMAKE_COMMAND}" -E env
            "ABIDW=${DIR}/fake-abidw.sh" "ABIDIFF=${DIR}/fake-abidiff.sh"
            "ABI_GATE_REPORT=${DIR}/${name}.txt" "ABI_GATE_RC=${abidiff_rc}"
            "HUNTING_ABI_LEDGER=${DIR}/ledger.txt"
            "${SH}" "${SCRIPT}" --lib "${WORK}/libhunting.so" --baseline "${WORK}/baseline.abi"
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL expected)
    list(APPEND problems "${name}: abi-check.sh exited ${rc}, expected ${expected}:\n${out}${err}")
  else()
    message(STATUS "${name}: exit ${rc} as expected")
  endif()
endforeach()
if(problems)
  string(REPLACE ";" "\n" problems "${problems}")
  message(FATAL_ERROR "${problems}")
endif()
