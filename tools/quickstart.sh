#!/bin/sh
# tools/quickstart.sh: one entry point for building and trying libhunting.
#
#   sh tools/quickstart.sh table2     build (Release, in build/) and run the headline
#                                     example ./build/examples/table2
#   sh tools/quickstart.sh test       build (Release, in build/) and run the test suite
#   sh tools/quickstart.sh sanitize   build with AddressSanitizer + UBSan (Debug, in
#                                     build-asan/) and run the test suite there
#   sh tools/quickstart.sh abi        compare the ABI with the committed baseline
#                                     (tools/abi-check.sh, with abigail-tools)
#   sh tools/quickstart.sh deps       only check (and install) the dependencies
#
# Works from any directory (it changes to the repository root).  On Debian and
# Ubuntu it first checks the dependencies with dpkg-query and, only if one is
# missing, names the packages it will install and installs them with apt-get
# (as root, or through sudo).  test and abi also install abigail-tools, so the
# ABI test runs on every machine.
# Environment: HUNTING_NO_INSTALL=1 (install nothing: report what is missing,
# and fail when a required package is), JOBS (parallel jobs; default nproc),
# CMAKE_ARGS (extra cmake options for the configure step).
set -eu

usage() {
    # the comment block at the top of this file
    awk 'NR == 1 { next } /^#/ { sub(/^# ?/, ""); print; next } { exit }' "$0"
}

if [ $# -gt 1 ]; then
    echo "quickstart: one mode expected, got $#: $*" >&2
    usage >&2
    exit 2
fi
mode=${1:-}
case "$mode" in
    table2|test|sanitize|abi|deps) ;;
    -h|--help|help) usage; exit 0 ;;
    "") echo "quickstart: no mode given" >&2; usage >&2; exit 2 ;;
    *) printf "quickstart: unknown mode '%.80s'\n" "$mode" >&2; usage >&2; exit 2 ;;
esac
NO_INSTALL=${HUNTING_NO_INSTALL:-0}

cd "$(dirname "$0")/.."
root=$(pwd)
JOBS=${JOBS:-$(nproc 2>/dev/null || echo 2)}
CMAKE_ARGS=${CMAKE_ARGS:-}

say() {
    printf '==> %s\n' "$*"
}

# Run a command, showing it first.
run() {
    printf '+ %s\n' "$*"
    "$@"
}

# --- build dependencies -------------------------------------------------------
installed() {
    status=$(dpkg-query -W -f='${Status}' "$1" 2>/dev/null) || return 1
    [ "$status" = "install ok installed" ]
}

# ensure_packages [abi]: the build and test dependencies (and abigail-tools
# with "abi").  Required: what the build needs; optional: what only some
# tests use when present (poppler-utils, librsvg2-bin).
ensure_packages() {
    with_abi=${1:-}
    if ! command -v dpkg-query >/dev/null 2>&1; then
        say "no dpkg-query: not a Debian system; assuming a C/C++ compiler, make, cmake,"
        say "pkg-config, LAPACKE, OpenBLAS, cmocka and cairo (with the DejaVu fonts) are"
        say "installed; the picture tests also use pdfinfo and rsvg-convert when present,"
        say "the Python package's tests python3 with numpy, matplotlib and pytest,"
        say "the ABI test abidw and abidiff (libabigail)"
        return 0
    fi
    missing=""
    optional=""
    # A compiler toolchain: build-essential, or gcc, g++ and make on their own.
    if ! installed build-essential; then
        if ! { installed gcc && installed g++ && installed make; }; then
            missing=" build-essential"
        fi
    fi
    # libcairo2-dev and fonts-dejavu-core: the hunting tool's pictures (cairo,
    # text in DejaVu Sans); libjansson-dev: its JSON output and model files;
    # abigail-tools: the ABI test and the abi mode.
    required="cmake pkg-config liblapacke-dev libopenblas-dev libcmocka-dev libcairo2-dev"
    required="$required fonts-dejavu-core libjansson-dev"
    if [ "$with_abi" = abi ]; then
        required="$required abigail-tools"
    fi
    for pkg in $required; do
        if ! installed "$pkg"; then
            missing="$missing $pkg"
        fi
    done
    # poppler-utils (pdfinfo) and librsvg2-bin (rsvg-convert): the tests that
    # parse the PDF and SVG pictures (skipped without them); python3-numpy,
    # python3-matplotlib, python3-pytest: the Python package's tests (the
    # ctest "python", skipped without numpy and pytest).
    for pkg in poppler-utils librsvg2-bin python3-numpy python3-matplotlib python3-pytest; do
        if ! installed "$pkg"; then
            optional="$optional $pkg"
        fi
    done
    if [ -z "$missing" ] && [ -z "$optional" ]; then
        say "dependencies present"
        return 0
    fi
    if [ "$NO_INSTALL" = 1 ]; then
        say "HUNTING_NO_INSTALL=1: installing nothing"
        if [ -n "$optional" ]; then
            say "missing optional packages (some tests are skipped without them):$optional"
        fi
        if [ -n "$missing" ]; then
            echo "quickstart: missing required packages:$missing" >&2
            echo "quickstart: install them: apt-get install$missing$optional" >&2
            exit 1
        fi
        say "required dependencies present"
        return 0
    fi
    say "will install these Debian packages with apt-get (HUNTING_NO_INSTALL=1 to install"
    say "nothing):$missing$optional"
    if [ "$(id -u)" -eq 0 ]; then
        sudo=""
    elif command -v sudo >/dev/null 2>&1; then
        sudo="sudo"
    else
        echo "quickstart: missing packages:$missing$optional" >&2
        echo "quickstart: run as root, or install them: apt-get install$missing$optional" >&2
        exit 1
    fi
    # shellcheck disable=SC2086  # the lists are package names
    run $sudo env DEBIAN_FRONTEND=noninteractive apt-get update
    # shellcheck disable=SC2086
    run $sudo env DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends \
        $missing $optional
}

# --- configure and build --------------------------------------------------------
# build_tree DIR cmake-options...
build_tree() {
    dir=$1
    shift
    # shellcheck disable=SC2086  # CMAKE_ARGS is a list of options
    run cmake -S . -B "$dir" "$@" $CMAKE_ARGS
    run cmake --build "$dir" -j "$JOBS"
}

case "$mode" in
    table2)
        ensure_packages
        build_tree build -DCMAKE_BUILD_TYPE=Release
        say "running the headline example"
        run ./build/examples/table2
        ;;
    test)
        ensure_packages abi
        build_tree build -DCMAKE_BUILD_TYPE=Release
        say "running the test suite"
        run ctest --test-dir build --output-on-failure -j "$JOBS"
        ;;
    sanitize)
        ensure_packages
        build_tree build-asan -DHUNTING_SANITIZE=ON -DCMAKE_BUILD_TYPE=Debug \
            -DHUNTING_BUILD_BENCH=OFF
        say "running the test suite under AddressSanitizer and UndefinedBehaviorSanitizer"
        ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1}
        UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
        export ASAN_OPTIONS UBSAN_OPTIONS
        say "ASAN_OPTIONS=$ASAN_OPTIONS UBSAN_OPTIONS=$UBSAN_OPTIONS"
        run ctest --test-dir build-asan --output-on-failure -j "$JOBS"
        ;;
    abi)
        ensure_packages abi
        run sh "$root/tools/abi-check.sh"
        ;;
    deps)
        ensure_packages abi
        ;;
esac
say "quickstart $mode: done"
