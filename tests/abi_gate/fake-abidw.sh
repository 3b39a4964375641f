#!/bin/sh
# Stand-in for abidw (tests/abi_gate.cmake): writes a corpus naming the 1.0 node.
while [ $# -gt 0 ]; do
    case "$1" in --out-file) out=$2; shift 2 ;; *) shift ;; esac
done
echo "<abi-corpus><elf-symbol name='hunting_strerror' version='HUNTING_1.0'/></abi-corpus>" > "$out"
