#!/bin/sh
# Side-by-side: AUTO-07p (Debian package auto-07p) and libhunting on the same
# wheelset cycle branch (bench/auto07p/, never part of the test suite).
#
#   sh bench/auto07p/run.sh [BUILD_DIR] [PRESET]      (defaults: build, lma-100k)
#
# wheelset.c is an AUTO-07p equation file whose right-hand side and Jacobian
# are libhunting's own model (hunting_system_rhs / _jacobian), so both codes
# continue the same equations.  Run 1 (c.wheelset.eq): straight running from
# 30 m/s in v to the Hopf point (HB); run 2 (c.wheelset.po): the periodic
# orbits from HB, NTST 60, NCOL 5, Floquet multipliers and fold detection
# (ISP 2, ILP 1), to 4000 points or v in [5, 200].  Printed: the CPU time of
# each code for its whole branch, the folds (LP) each located, and the ratio.
set -eu
here=$(cd "$(dirname "$0")" && pwd)
build=$(cd "${1:-build}" && pwd)
preset=${2:-lma-100k}
auto_dir=${AUTO_DIR:-/usr/lib/auto-07p}
if [ ! -d "$auto_dir/lib" ]; then
    echo "run.sh: AUTO-07p not found in $auto_dir (apt-get install auto-07p)" >&2
    exit 1
fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cc -O2 -c -I"$build/../include" -I"$here/../../include" -I"$auto_dir/include" -I/usr/include \
    "$here/wheelset.c" -o "$work/wheelset.o"
gfortran -fopenmp "$work/wheelset.o" -o "$work/wheelset.exe" "$auto_dir"/lib/*.o -L"$auto_dir/lib" \
    -lauto_c -L"$build/lib" -lhunting -Wl,-rpath,"$build/lib"
cd "$work"
export HUNTING_PRESET="$preset" OMP_NUM_THREADS=1
cp "$here/c.wheelset.eq" fort.2
./wheelset.exe > eq.out 2>&1
hb=$(awk '$3 == "HB" { print $4; exit }' eq.out)
[ -n "$hb" ] || { echo "run.sh: AUTO-07p found no Hopf point" >&2; cat eq.out >&2; exit 1; }
cp fort.8 fort.3
sed "s/IRS =   2/IRS =   $hb/" "$here/c.wheelset.po" > fort.2
t0=$(date +%s.%N)
/usr/bin/time -f "%U %S" -o auto.time ./wheelset.exe > po.out 2>&1 || true
t1=$(date +%s.%N)
/usr/bin/time -f "%U %S" -o lh.time "$build/tools/hunting" cycles --preset "$preset" --pd-depth 0 \
    --format json > lh.json
auto_cpu=$(awk '{ print $1 + $2 }' auto.time)
lh_cpu=$(awk '{ print $1 + $2 }' lh.time)
echo "preset $preset"
echo "AUTO-07p: $(grep -c "^ *-\?2 " fort.7 || true) points, CPU $auto_cpu s (wall $(echo "$t1 - $t0" | bc) s; OMP_NUM_THREADS=1)"
echo "  folds (LP) and end of the branch:"
# fort.7: TY 5 = LP (periodic orbits), 7 = PD, 9 = end point, -9 = no convergence (10 digits)
awk '($1 == 2 || $1 == -2) && ($3 == 5 || $3 == 7 || $3 == 9 || $3 == -9 || $3 == -4) {
       t = $3 == 5 ? "LP" : $3 == 7 ? "PD" : $3 == 9 ? "EP" : $3 == -4 ? "UZ" : "MX";
       printf "    %s v = %.10f, max |y| = %.6g m (point %d)\n", t, $5, $7, $2 < 0 ? -$2 : $2 }' fort.7
echo "libhunting (hunting cycles, Hopf search included): CPU $lh_cpu s"
python3 -c 'import json,sys; d=json.load(open("lh.json")); [print("    %s v = %.10f, max |y| = %.6g m" % (s["type"], s["speed"], s["amplitude_mm"]/1e3)) for s in d["special"]]'
echo "ratio AUTO-07p / libhunting (CPU): $(echo "scale=1; $auto_cpu / $lh_cpu" | bc)"
