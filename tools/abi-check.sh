#!/bin/sh
# tools/abi-check.sh: compare the ABI of libhunting.so with the committed
# baseline abi/libhunting-<version>.abi (abidw/abidiff from libabigail; Debian
# package abigail-tools).
#
#   sh tools/abi-check.sh                 full check: build the library into build-abi/
#                                         (RelWithDebInfo, -fno-eliminate-unused-debug-types)
#                                         and compare functions, types and public enums
#   sh tools/abi-check.sh --lib PATH      check an existing library (the ctest abi_baseline
#                                         passes the one of its build tree): functions and
#                                         the types they use; only ELF symbols if PATH
#                                         has no debug info (a Release build)
#   sh tools/abi-check.sh --update        (re)write the baseline from a full-check build
#   options: --baseline FILE (default abi/libhunting-<HUNTING_VERSION_STRING>.abi,
#            else the newest abi/libhunting-*.abi), --build-dir DIR (default build-abi)
#
# Corpora are written with
#   abidw --headers-dir include/hunting --drop-private-types --load-all-types
#         --no-corpus-path --no-comp-dir-path --short-locs
# so they hold the exported functions with their types and the public enums
# (their values are part of the ABI), and no paths of the machine.  The full
# check compares with `abidiff -t` (types unreachable from functions too: the
# enums); -fno-eliminate-unused-debug-types makes every public type present in
# the DWARF whether the library code uses it or not, so the baseline does not
# depend on internal code.  Types defined outside include/hunting/ (the
# library's private structs, system headers) and reserved _names are suppressed
# in the comparison by a suppression file written next to the corpus, so only
# the public surface counts (abidiff's default filter of harmless changes, such
# as adding const to a pointed-to parameter type or an enumerator, stays on).
# Verdict: anything removed or changed fails (abidiff's summary counts, its
# error and incompatible-change bits: the incompatible bit alone misses changes
# such as an enumerator's value); an added function passes only when the
# symbol ledger abi/ledger.txt lists it under a version node the baseline does
# not have (HUNTING_1.1, ...).
#
# Exit status: 0 same ABI; 1 the ABI differs, or an error; 2 bad usage;
# 77 skipped (abidw/abidiff not installed, or no baseline committed yet).
set -eu

root=$(cd "$(dirname "$0")/.." && pwd)
lib=""
baseline=""
update=0
full=1
build_dir="$root/build-abi"

usage() {
    # the comment block at the top of this file
    awk 'NR == 1 { next } /^#/ { sub(/^# ?/, ""); print; next } { exit }' "$0"
}

while [ $# -gt 0 ]; do
    case "$1" in
        --lib) [ $# -ge 2 ] || { usage >&2; exit 2; }; lib=$2; full=0; shift 2 ;;
        --baseline) [ $# -ge 2 ] || { usage >&2; exit 2; }; baseline=$2; shift 2 ;;
        --build-dir) [ $# -ge 2 ] || { usage >&2; exit 2; }; build_dir=$2; shift 2 ;;
        --update) update=1; shift ;;
        -h|--help) usage; exit 0 ;;
        *) echo "abi-check: unknown argument '$1'" >&2; usage >&2; exit 2 ;;
    esac
done

ABIDW=${ABIDW:-abidw}
ABIDIFF=${ABIDIFF:-abidiff}
for tool in "$ABIDW" "$ABIDIFF"; do
    if ! command -v "$tool" >/dev/null 2>&1; then
        echo "abi-check: SKIPPED: $tool not found (Debian: apt-get install abigail-tools)"
        exit 77
    fi
done

version=$(sed -n 's/^#define HUNTING_VERSION_STRING "\(.*\)"$/\1/p' "$root/include/hunting/version.h")
if [ -z "$version" ]; then
    echo "abi-check: cannot read HUNTING_VERSION_STRING from include/hunting/version.h" >&2
    exit 1
fi

if [ -z "$baseline" ]; then
    baseline="$root/abi/libhunting-$version.abi"
    if [ ! -f "$baseline" ] && [ "$update" -eq 0 ]; then
        # shellcheck disable=SC2012  # version sort of a few fixed names
        newest=$(ls "$root"/abi/libhunting-*.abi 2>/dev/null | sort -V | tail -n 1 || true)
        if [ -n "$newest" ]; then
            baseline=$newest
        fi
    fi
fi
if [ "$update" -eq 0 ] && [ ! -f "$baseline" ]; then
    echo "abi-check: SKIPPED: no baseline $baseline (create it with: sh tools/abi-check.sh --update)"
    exit 77
fi

if [ "$update" -eq 1 ] && [ "$full" -eq 0 ]; then
    echo "abi-check: --update writes the baseline from its own build; drop --lib" >&2
    exit 2
fi

if [ "$full" -eq 1 ]; then
    echo "abi-check: building the library with full debug info in $build_dir"
    cmake -S "$root" -B "$build_dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
        -DCMAKE_C_FLAGS=-fno-eliminate-unused-debug-types -DHUNTING_SANITIZE=OFF \
        -DHUNTING_BUILD_TESTS=OFF -DHUNTING_BUILD_EXAMPLES=OFF \
        -DHUNTING_BUILD_TOOLS=OFF -DHUNTING_BUILD_BENCH=OFF >/dev/null
    cmake --build "$build_dir" --target hunting -j "$(nproc 2>/dev/null || echo 2)" >/dev/null
    lib="$build_dir/lib/libhunting.so"
fi
if [ ! -f "$lib" ]; then
    echo "abi-check: no library at $lib (build it first)" >&2
    exit 1
fi

has_dwarf=0
if LC_ALL=C readelf -S "$lib" 2>/dev/null | grep -q '\.debug_info'; then
    has_dwarf=1
fi

current="$(dirname "$lib")/libhunting-current.abi"
echo "abi-check: abidw $lib -> $current"
"$ABIDW" --headers-dir "$root/include/hunting" --drop-private-types --load-all-types \
    --no-corpus-path --no-comp-dir-path --short-locs --out-file "$current" "$lib"

if [ "$update" -eq 1 ]; then
    if [ "$has_dwarf" -eq 0 ]; then
        echo "abi-check: $lib has no debug info; a baseline needs types" >&2
        exit 1
    fi
    mkdir -p "$(dirname "$baseline")"
    cp "$current" "$baseline"
    echo "abi-check: wrote baseline $baseline"
    exit 0
fi

# Only public types count.  Basic types (double, int) have no location and stay
# in, so a parameter changing from double to float is still reported.
suppr="$(dirname "$lib")/libhunting-private-types.suppr"
public_headers=""
for h in "$root"/include/hunting/*.h; do
    public_headers="${public_headers:+$public_headers, }$(basename "$h")"
done
cat > "$suppr" <<SUPPR
# written by tools/abi-check.sh: the private types of libhunting
[suppress_type]
  label = types defined outside the public headers include/hunting/
  source_location_not_in = $public_headers
[suppress_type]
  label = reserved names without a location (system headers' internals)
  name_regexp = ^_
SUPPR

if [ "$full" -eq 1 ]; then
    diff_opts="-t"
    echo "abi-check: abidiff -t $baseline $current"
elif [ "$has_dwarf" -eq 1 ]; then
    diff_opts=""
    echo "abi-check: comparing functions and the types they use (the public enums"
    echo "           only in the full check: sh tools/abi-check.sh)"
    echo "abi-check: abidiff $baseline $current"
else
    diff_opts=""
    echo "abi-check: WARNING: $lib has no debug info: comparing ELF symbols only."
    echo "           For the full check run: sh tools/abi-check.sh"
    echo "abi-check: abidiff $baseline $current"
fi

set +e
"$ABIDIFF" $diff_opts --suppressions "$suppr" "$baseline" "$current" > "$current.diff" 2>&1
rc=$?
set -e
cat "$current.diff"

# The verdict.  abidiff exits non-zero (bit 4) when a function is only added,
# which 1.x allows; so its report is read instead: anything removed or changed
# fails (functions, variables, ELF symbols, types and enumerator values), as do
# abidiff's error bits and its incompatible-change bit; an added function
# passes only when the ledger lists it under a version node that the baseline
# does not have (a newer HUNTING_1.<x>).
ledger="${HUNTING_ABI_LEDGER:-$root/abi/ledger.txt}"   # (the abi_gate test passes its own)
fail=0
why=""
if [ $((rc & 3)) -ne 0 ]; then
    fail=1; why="abidiff failed (exit status $rc)"
fi
if [ $((rc & 8)) -ne 0 ]; then
    fail=1; why="${why:+$why; }abidiff found an incompatible change"
fi
removed_changed=$(sed -n \
    -e 's/^Functions changes summary: \([0-9]*\) Removed, \([0-9]*\) Changed.*/\1 \2/p' \
    -e 's/^Variables changes summary: \([0-9]*\) Removed, \([0-9]*\) Changed.*/\1 \2/p' \
    -e 's/^Function symbols changes summary: \([0-9]*\) Removed.*/\1 0/p' \
    -e 's/^Variable symbols changes summary: \([0-9]*\) Removed.*/\1 0/p' \
    -e 's/^Unreachable types summary: \([0-9]*\) removed[^,]*, \([0-9]*\) changed.*/\1 \2/p' \
    "$current.diff" | awk '{ s += $1 + $2 } END { print s + 0 }')
if [ "$removed_changed" -ne 0 ]; then
    fail=1; why="${why:+$why; }$removed_changed removed or changed function(s), variable(s), symbol(s) or type(s)"
fi
# A change abidiff prints without a summary line (e.g. an enumerator's value in
# a type reachable from a function) still sets bit 4 with no addition listed.
added=$(sed -n 's/.*\[A\].*{\(hunting_[a-z0-9_]*\)@@\(HUNTING_[0-9.]*\)}.*/\1 \2/p; s/^ *\[A\] \(hunting_[a-z0-9_]*\)@@\(HUNTING_[0-9.]*\).*/\1 \2/p' "$current.diff" | sort -u)
if [ $((rc & 4)) -ne 0 ] && [ -z "$added" ] && [ "$fail" -eq 0 ]; then
    fail=1; why="abidiff reports an ABI change that is not an addition"
fi
base_nodes=$(sed -n "s/.*version='\(HUNTING_[0-9.]*\)'.*/\1/p" "$baseline" | sort -u)
if [ -n "$added" ]; then
    echo "$added" | while read -r sym node; do
        lnode=$(sed 's/#.*//' "$ledger" | awk -v s="$sym" 'NF == 2 && $2 == s { print $1 }')
        if [ "$lnode" != "$node" ]; then
            echo "abi-check: added $sym@@$node is not under that node in abi/ledger.txt (ledger: '${lnode:-absent}')"
            echo bad
        elif echo "$base_nodes" | grep -qx "$node"; then
            echo "abi-check: added $sym under $node, a node the baseline already has: new functions go under a new node"
            echo bad
        else
            echo "abi-check: added $sym under the new node $node: allowed" >&2
        fi
    done > "$current.added"
    if grep -qx bad "$current.added"; then
        grep -v '^bad$' "$current.added"
        fail=1; why="${why:+$why; }an added function is not under a new node of the ledger"
    fi
fi
if [ "$fail" -ne 0 ]; then
    echo "abi-check: FAILED against $(basename "$baseline"): $why"
    echo "           1.x keeps every function, type and enumerator value of 1.0.0; additions"
    echo "           go under a new node of abi/ledger.txt (sh tools/abi-ledger.sh --add"
    echo "           HUNTING_1.<x>).  A new major version writes a new baseline:"
    echo "             sh tools/abi-check.sh --update"
    exit 1
fi
if [ -n "$added" ]; then
    echo "abi-check: OK: compatible with $(basename "$baseline") ($(echo "$added" | wc -l) function(s) added under new nodes)"
else
    echo "abi-check: OK: ABI identical to $(basename "$baseline")"
fi
exit 0
