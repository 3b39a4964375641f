#!/usr/bin/python3
"""Writes tests/golden/cycles.json: the period-1 hunting-cycle branch of each
preset by the shooting oracle (cycles_oracle.py), its folds (LPC) and period
doublings (PD), the stability between them, and V_N.  Offline:
    cd tests/golden/oracle && /usr/bin/python3 make_cycles_golden.py [PRESET...]
(a few minutes per preset; it prints the branch it scans)."""
import json
import os
import pickle
import sys

import mpmath as mp
import numpy as np
from scipy.optimize import brentq

import cycles_oracle
from cycles_oracle import Shooting
from hopf_oracle import Model, hopf_point
from golden_json import check_value, check_equals, check_length, write

HERE = os.path.dirname(os.path.abspath(__file__))
OUT = os.path.dirname(HERE)

# A priori tolerances (README.md).
TOL_SPECIAL = 1e-6   # speed and period of a fold / period doubling, V_N
TOL_AMP = 1e-4       # max|y| at a special point

VMAX = 200.0   # the CLI's default --vmax
# lma-50k: above 13.3 mm (v = 54.6 m/s, after its second PD) the shooting
# Newton stalls (the orbit nears the 0.037 mm wide Gaussian term at -13.52 mm),
# so the oracle's scan of that branch ends at A = 13.3 mm.
SCAN_AMAX = {"lma-50k": 13.3e-3}


def scan(preset):
    cache = "/tmp/golden_scan_%s.pkl" % preset
    sh = Shooting(preset)
    if os.path.exists(cache):
        with open(cache, "rb") as f:
            r, pts = pickle.load(f)
        return sh, r, pts
    m = Model(preset)
    r = hopf_point(m, Model.params(), 5, 200)
    ev, er = mp.eig(m.A(r["speed"], Model.params()))
    k = min(range(4), key=lambda i: abs(ev[i] - 1j * r["omega"]))
    q = np.array([complex(er[i, k]) for i in range(4)])
    q = q / q[0]
    A = 0.05e-3
    orb = sh.solve(A, [A * q[2].real, A * q[3].real, 2 * np.pi / float(r["omega"]),
                       float(r["speed"])])
    pts = [orb]
    A = orb["A"]
    while A < SCAN_AMAX.get(preset, 14.5e-3) and orb["v"] <= VMAX:
        h = 0.25e-3 if A < 10e-3 else 0.05e-3
        dvmax = max(2.0, 0.04 * orb["v"])                 # |dv| <= 2 m/s or 4 % a step
        h = min(h, dvmax / max(abs(orb["dvdA"]), 1e-300))
        while True:
            try:
                new = sh.solve(A + h, orb["u"] + orb["dudA"] * h)
                if abs(new["v"] - orb["v"]) > 2.5 * dvmax:
                    raise RuntimeError("step too long")
                break
            except (RuntimeError, OverflowError, np.linalg.LinAlgError):
                h /= 2
                if h < 1e-9:
                    raise
        orb = new
        A = orb["A"]
        pts.append(orb)
        print("%s A %8.4f mm v %14.9f T %.8f dv/dA %+.3e det(M+I) %+.3e stable %d"
              % (preset, A * 1e3, orb["v"], orb["T"], orb["dvdA"], orb["detMI"], sh.stable(orb)),
              flush=True)
    with open(cache, "wb") as f:
        pickle.dump((r, [{k: o[k] for k in o if k != "sol"} for o in pts]), f)
    return sh, r, pts


def locate(sh, pts, key):
    """Roots of orb[key] between consecutive scan points, by Brent in A."""
    out = []
    for a, b in zip(pts, pts[1:]):
        if np.sign(a[key]) == np.sign(b[key]):
            continue
        cache = {}

        def g(A):
            near = a if abs(A - a["A"]) < abs(A - b["A"]) else b
            o = sh.solve(A, near["u"] + near["dudA"] * (A - near["A"]))
            cache[A] = o
            return o[key]
        A = brentq(g, a["A"], b["A"], xtol=1e-15, rtol=1e-14)
        o = cache.get(A) or sh.solve(A, a["u"] + a["dudA"] * (A - a["A"]))
        # integration error estimate: the same orbit with rtol 1e-10
        cycles_oracle.RTOL = 1e-10
        try:
            o["v_err"] = abs(sh.solve(A, o["u"])["v"] - o["v"])
        except RuntimeError:
            o["v_err"] = float("nan")
        cycles_oracle.RTOL = 1e-12
        out.append(o)
    return out


def main(presets):
    for pr in presets:
        path = os.path.join(OUT, "cycles_%s.json" % pr)
        cases = []
        sh, hp, pts = scan(pr)
        lpc = locate(sh, pts, "dvdA")
        pd = locate(sh, pts, "detMI")
        spec = sorted([("LPC", o) for o in lpc] + [("PD", o) for o in pd], key=lambda t: t[1]["A"])
        cmd = ["cycles", "--preset", pr, "--format", "json"]
        ch = []
        if pr not in SCAN_AMAX:
            ch.append(check_length(cmd, "folds", len(lpc), "shooting oracle: sign changes of dv/dA "
                                   "along the period-1 branch scanned in A (steps of at most 0.25 mm to 10 mm, "
                               "0.05 mm beyond and 2 m/s in v) up to v = %g m/s" % VMAX))
        else:
            print(pr, "scan ended at A = %g mm, v = %g m/s: the number of folds is not checked"
                  % (pts[-1]["A"] * 1e3, pts[-1]["v"]))
        o_sh = ("shooting oracle (DOP853 rtol 1e-12 with variational equations, Newton on "
                "(psi0, psi0', T, v) at y0 = A, y0' = 0), %s located by Brent's method in A; "
                "integration error of v at that A (rtol 1e-10 vs 1e-12): %.1e m/s")
        for i, o in enumerate(lpc):
            oo = o_sh % ("fold: dv/dA = 0", o["v_err"])
            ch.append(check_value(cmd, "folds/%d/speed" % i, o["v"], oo, rel=TOL_SPECIAL))
            ch.append(check_value(cmd, "folds/%d/period" % i, o["T"], oo, rel=TOL_SPECIAL))
            ch.append(check_value(cmd, "folds/%d/amplitude_mm" % i, sh.max_abs_y(o) * 1e3,
                                  oo + "; max|y| over the orbit (dense output, 20001 samples)",
                                  rel=TOL_AMP))
        for i, (t, o) in enumerate(spec):
            oo = o_sh % ("fold: dv/dA = 0" if t == "LPC" else "period doubling: det(M + I) = 0",
                         o["v_err"])
            ch.append(check_equals(cmd, "special/%d/type" % i, t, oo))
            ch.append(check_value(cmd, "special/%d/speed" % i, o["v"], oo, rel=TOL_SPECIAL))
            ch.append(check_value(cmd, "special/%d/period" % i, o["T"], oo, rel=TOL_SPECIAL))
        # stability between special points, from the scan's multipliers
        edges = [("HOPF", hp["speed"], 0.0)] + [(t, o["v"], o["A"]) for t, o in spec]
        windows = []
        for j, (t, vv, A0) in enumerate(edges):
            A1 = edges[j + 1][2] if j + 1 < len(edges) else 1.0
            inside = [p for p in pts if A0 < p["A"] < A1]
            if not inside:   # two special points closer than a scan step: solve between
                near = min(pts, key=lambda p: abs(p["A"] - 0.5 * (A0 + A1)))
                Am = 0.5 * (A0 + A1)
                inside = [sh.solve(Am, near["u"] + near["dudA"] * (Am - near["A"]))]
            st = {sh.stable(p) for p in inside}
            if len(st) != 1:
                raise RuntimeError("%s: stability changes between special points %d and %d: "
                                   "a Neimark-Sacker point or a missed special point" % (pr, j, j + 1))
            if st == {True}:
                windows.append((vv, edges[j + 1][1] if j + 1 < len(edges) else VMAX,
                                t, edges[j + 1][0] if j + 1 < len(edges) else "range"))
        print(pr, "stable windows", windows)
        # V_N: the lowest speed of a stable period-1 cycle
        vn = min(min(w[0], w[1]) for w in windows)
        ow = min(windows, key=lambda w: min(w[0], w[1]))
        edge = ow[2] if ow[0] <= ow[1] else ow[3]
        ch.append(check_value(cmd, "nonlinear_critical_speed", vn,
                              "shooting oracle: the lowest speed of the stable windows of the "
                              "period-1 branch (multipliers of the scanned orbits between the "
                              "located special points); that edge is a %s" % edge,
                              rel=TOL_SPECIAL))
        ch.append(check_equals(cmd, "nonlinear_critical_at_fold", "ON" if edge == "LPC" else "OFF",
                               "the V_N edge found by the oracle is a %s" % edge))
        for i, w in enumerate(windows):
            lo, hi = min(w[0], w[1]), max(w[0], w[1])
            sel = "stable_windows/%d/" % i
            ch.append(check_value(cmd, sel + "from", lo, "shooting oracle: stable window "
                                  "%s -> %s of the period-1 branch" % (w[2], w[3]),
                                  rel=TOL_SPECIAL))
            if w[3] != "range":
                ch.append(check_value(cmd, sel + "to", hi, "shooting oracle: stable window "
                                      "%s -> %s" % (w[2], w[3]), rel=TOL_SPECIAL))
        cases.append({"name": "cycles_" + pr, "command": cmd, "checks": ch,
                      "note": "period-1 branch only: the oracle does not follow the period-2 "
                              "branches born at the PD points"})
        for t, o in spec:
            print("%s %s v %.12f T %.12f A %.6f mm max|y| %.6f mm v_err %.1e"
                  % (pr, t, o["v"], o["T"], o["A"] * 1e3, sh.max_abs_y(o) * 1e3, o["v_err"]))
        write(path, "hunting cycles: folds, period doublings, stable windows and V_N of the "
              "period-1 branch", "tests/golden/oracle/make_cycles_golden.py (scipy DOP853 "
              "shooting)", cases)


if __name__ == "__main__":
    main(sys.argv[1:] or ["lma-100k", "lma-200k", "lma-50k"])
