#!/bin/sh
# Stand-in for abidiff (tests/abi_gate.cmake): prints the canned report
# $ABI_GATE_REPORT and exits with its status $ABI_GATE_RC.
cat "$ABI_GATE_REPORT"
exit "$ABI_GATE_RC"
