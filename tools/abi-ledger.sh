#!/bin/sh
# tools/abi-ledger.sh: keep the symbol ledger abi/ledger.txt in step with the
# public headers.
#
#   sh tools/abi-ledger.sh                 list the functions declared HUNTING_API in
#                                          include/hunting/*.h that the ledger lacks, and
#                                          the ledger entries no header declares (exit 1
#                                          if there is any)
#   sh tools/abi-ledger.sh --add NODE      append the missing ones under NODE (e.g.
#                                          HUNTING_1.1: the node of the next release)
#
# A function is part of the ABI only once it is in the ledger (cmake/ledger.cmake
# writes the version script from it); removing a ledger line is an ABI break and
# tools/abi-check.sh refuses it against the baseline.
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
ledger="$root/abi/ledger.txt"
node=""
case "${1:-}" in
    "") ;;
    --add) [ $# -eq 2 ] || { echo "usage: $0 [--add HUNTING_<major>.<minor>]" >&2; exit 2; }
           node=$2
           case "$node" in HUNTING_[0-9]*.[0-9]*) ;; *) echo "abi-ledger: bad node '$node'" >&2; exit 2 ;; esac ;;
    -h|--help) awk 'NR == 1 { next } /^#/ { sub(/^# ?/, ""); print; next } { exit }' "$0"; exit 0 ;;
    *) echo "abi-ledger: unknown argument '$1'" >&2; exit 2 ;;
esac

tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
# Declarations: comments and preprocessor lines removed, then every
# "HUNTING_API <type> name(" (export.h defines the macro and is skipped).
for h in "$root"/include/hunting/*.h; do
    [ "$(basename "$h")" = export.h ] && continue
    cat "$h"
done | awk '
    BEGIN { incomment = 0 }
    {
        line = $0; out = ""
        while (length(line) > 0) {
            if (incomment) {
                i = index(line, "*/"); if (i == 0) { line = ""; break }
                line = substr(line, i + 2); incomment = 0
            } else {
                i = index(line, "/*")
                if (i == 0) { out = out line; line = ""; break }
                out = out substr(line, 1, i - 1) " "; line = substr(line, i + 2); incomment = 1
            }
        }
        if (out ~ /^[ \t]*#/) next
        printf "%s ", out
    }' | grep -o 'HUNTING_API[^;(){}]*(' | sed 's/[ \t]*($//; s/.*[ *]//' | sort -u > "$tmp/declared"
sed 's/#.*//' "$ledger" | awk 'NF == 2 { print $2 }' | sort -u > "$tmp/ledger"
comm -23 "$tmp/declared" "$tmp/ledger" > "$tmp/missing"
comm -13 "$tmp/declared" "$tmp/ledger" > "$tmp/stale"

if [ -n "$node" ]; then
    if [ -s "$tmp/missing" ]; then
        sed "s/^/$node /" "$tmp/missing" >> "$ledger"
        echo "abi-ledger: added $(wc -l < "$tmp/missing") function(s) under $node"
    else
        echo "abi-ledger: nothing to add"
    fi
    [ -s "$tmp/stale" ] && { echo "abi-ledger: in the ledger but declared in no header (an ABI break):"; cat "$tmp/stale"; exit 1; }
    exit 0
fi
status=0
if [ -s "$tmp/missing" ]; then
    echo "abi-ledger: declared HUNTING_API but not in abi/ledger.txt (add under the next node):"
    cat "$tmp/missing"; status=1
fi
if [ -s "$tmp/stale" ]; then
    echo "abi-ledger: in abi/ledger.txt but declared in no header:"
    cat "$tmp/stale"; status=1
fi
[ "$status" -eq 0 ] && echo "abi-ledger: the ledger lists exactly the $(wc -l < "$tmp/declared") public functions"
exit $status
