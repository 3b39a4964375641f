#!/usr/bin/python3
"""Writes tests/golden/hopf.json, hopf_curve.json and critical_line.json from
the high-precision oracles of hopf_oracle.py (mpmath, 40 digits).  Offline:
    cd tests/golden/oracle && /usr/bin/python3 make_hopf_golden.py
(about a minute).  See ../README.md for the tolerances."""
import os
import mpmath as mp

from hopf_oracle import Model, hopf_point, hopf_speed, hopf_speed_closed_form, lyapunov, type_of
from golden_json import check_value, check_equals, check_length, write

HERE = os.path.dirname(os.path.abspath(__file__))
OUT = os.path.dirname(HERE)

# A priori tolerances (see README.md): the library computes in double
# precision with Newton refinements converged to ~1e-12; these leave two to
# four orders of magnitude for platforms and compilers, no more.
TOL_SPEED = 1e-10   # V_H and omega at a Hopf point in the speed
TOL_L1 = 1e-8       # l1, c1_real, a_y: eigenvectors and tensors in double
TOL_2PAR = 1e-8     # a point of a two-parameter curve located by a root finder

HURWITZ = ("Routh-Hurwitz: the Hurwitz determinant a3 a2 a1 - a3^2 a0 - a1^2 a4 = 0 of the "
           "characteristic polynomial of the sympy Jacobian at y = 0 (lam(0) of the preset's "
           "Gaussian fit, Ft'(0) = 2 p1 q1), root in mpmath at 40 digits, omega^2 = a1/a3; "
           "agrees with the closed form V^2 = A B C1 C2 / (A^2 Q + B^2 m J - A B P) to %s")
KUZ = ("Kuznetsov's projection formula in mpmath (40 digits) with sympy's second and third "
       "derivatives of the printed equations at y = 0, <q,q> = 1, <p,q> = 1, state in SI units; "
       "%s")
AMP = ("a_y = 2 |q_y| sqrt(|mu'/c1_real|) * 1000 mm (include/hunting/hopf.h), mu' = "
       "Re <p, dA/dv q>, from the same mpmath computation")


def hopf_checks(cmd, base, model, par, with_amp=True, vmin=5, vmax=300, key=None):
    r = hopf_point(model, par, vmin, vmax)
    ch = []
    if key is not None:
        ch.append(check_value(cmd, base + key[0], key[1], "the requested parameter value",
                              abs_=0))
    agree = ""
    if key is None:
        vc, _ = hopf_speed_closed_form(model.preset, par)
        agree = mp.nstr(abs(vc - r["speed"]) / r["speed"], 2) + " relative"
    ch.append(check_value(cmd, base + "speed", r["speed"], HURWITZ % (agree or "the same digits"),
                          rel=TOL_SPEED))
    ch.append(check_value(cmd, base + "omega", r["omega"], HURWITZ % (agree or "the same digits"),
                          rel=TOL_SPEED))
    ch.append(check_value(cmd, base + "l1", r["l1"], KUZ % "l1 = Re(c)/(2 omega)", rel=TOL_L1))
    ch.append(check_value(cmd, base + "c1_real", r["c1_real"], KUZ % "c1_real = Re(c)/2",
                          rel=TOL_L1))
    if with_amp:
        ch.append(check_equals(cmd, base + "type", type_of(r),
                               KUZ % "type: the sign of Re(c), |Re c| = %s of |T1|+|T2|+|T3|"
                               % mp.nstr(abs(2 * r["c1_real"]) / sum(abs(t) for t in r["terms"]), 3)))
        ch.append(check_value(cmd, base + "amplitude_y_mm_per_sqrt_mps", r["a_y_mm"], AMP,
                              rel=TOL_L1))
        ch.append(check_equals(cmd, base + "amplitude_side", r["side"], AMP + "; side of sign(-mu'/c1_real)"))
    return r, ch


def hopf_cases():
    cases = []
    for pr in ("lma-50k", "lma-100k", "lma-200k"):
        cmd = ["hopf", "--preset", pr, "--format", "json"]
        m = Model(pr)
        par = Model.params()
        r, ch = hopf_checks(cmd, "hopf/0/", m, par, vmin=5, vmax=200)
        ch.insert(0, check_length(cmd, "hopf", 1, "Hurwitz determinant: one sign change in "
                                  "[5, 200] m/s (scanned at 400 speeds)"))
        ch.append(check_value(cmd, "hopf/0/unstable_count", 0, "eigenvalues at V_H (1 -/+ 1e-6): "
                              "all Re < 0 below, one pair Re > 0 above", abs_=0))
        cases.append({"name": "hopf_" + pr, "command": cmd, "checks": ch})
        print(pr, "V_H", mp.nstr(r["speed"], 17), "l1", mp.nstr(r["l1"], 17))
    return cases


def gh_point(model, p2name, lo, hi, over=None):
    """The K where l1(V_H(K)) = 0, by the Illinois root finder on [lo, hi]."""
    over = over or {}

    def l1_at(K):
        par = Model.params(**dict(over, **{p2name: K}))
        return hopf_point(model, par)["l1"]

    K = mp.findroot(l1_at, (mp.mpf(lo), mp.mpf(hi)), solver="illinois", tol=mp.mpf(10) ** (-28))
    par = Model.params(**dict(over, **{p2name: K}))
    return K, hopf_point(model, par)


def speed_reaches(model, p2name, lo, hi, target):
    def f(K):
        return hopf_point(model, Model.params(**{p2name: K}), 5, 1000)["speed"] - target
    K = mp.findroot(f, (mp.mpf(lo), mp.mpf(hi)), solver="illinois", tol=mp.mpf(10) ** (-28))
    return K, hopf_point(model, Model.params(**{p2name: K}), 5, 1000)


def curve_cases():
    cases = []
    # (preset, parameter, from, to, GH bracket or None, end: ("vmax", bracket) or ("to",))
    specs = [("lma-100k", "K1x", 1e6, 6e6, (3.0e6, 4.0e6), ("vmax", (4.09e6, 4.1e6))),
             ("lma-200k", "K1x", 1e6, 6e6, (3.0e6, 3.8e6), ("vmax", (4.46e6, 4.48e6))),
             ("lma-50k", "K1x", 1e6, 6e6, None, ("vmax", (2.78e6, 2.8e6))),
             ("lma-200k", "K1y", 2e6, 1e6, None, ("to",)),
             ("lma-50k", "lam_scale", 1, 0.5, None, ("to",))]
    for pr, pn, a, b, ghb, end in specs:
        cmd = ["hopf-curve", "--param", pn, "--from", "%g" % a, "--to", "%g" % b,
               "--preset", pr, "--format", "json"]
        m = Model(pr)
        ch = []
        par = Model.params(**{pn: a})
        _, c0 = hopf_checks(cmd, "points/0/", m, par, with_amp=False, key=(pn, a))
        ch += c0
        if ghb is None:
            # l1 has one sign along the sampled curve: no GH point.
            ks = [a + (b - a) * i / 8 for i in range(9)]
            if end[0] == "vmax":
                ks = [k for k in ks if hopf_speed(m, Model.params(**{pn: k})) is not None]
            signs = {mp.sign(hopf_point(m, Model.params(**{pn: k}))["l1"]) for k in ks}
            if len(signs) == 1:
                ch.append(check_length(cmd, "gh", 0, "l1 (Kuznetsov oracle) has one sign at %d "
                                       "points spread over the curve" % len(ks)))
        else:
            K, r = gh_point(m, pn, *ghb)
            o = ("generalised Hopf point: root of the l1 oracle along the Hurwitz oracle's V_H(%s) "
                 "(Illinois in mpmath)" % pn)
            ch.append(check_length(cmd, "gh", 1, o + "; one sign change of l1 on the curve"))
            ch.append(check_value(cmd, "gh/0/" + pn, K, o, rel=TOL_2PAR))
            ch.append(check_value(cmd, "gh/0/speed", r["speed"], o, rel=TOL_2PAR))
            print(pr, pn, "GH", mp.nstr(K, 15), mp.nstr(r["speed"], 15))
        if end[0] == "vmax":
            K, r = speed_reaches(m, pn, *end[1], 300)
            o = "the %s where the Hurwitz oracle's V_H = 300 m/s (--vmax default), Illinois" % pn
            ch.append(check_value(cmd, "points/-1/speed", 300, "the end of the speed range", abs_=0))
            ch.append(check_value(cmd, "points/-1/" + pn, K, o, rel=TOL_2PAR))
            ch.append(check_value(cmd, "points/-1/omega", r["omega"], o, rel=TOL_2PAR))
            ch.append(check_value(cmd, "points/-1/l1", r["l1"], KUZ % "at that point", rel=1e-6))
        else:
            _, c1 = hopf_checks(cmd, "points/-1/", m, Model.params(**{pn: b}), with_amp=False,
                                key=(pn, b))
            ch += c1
        name = "hopf_curve_%s_%s" % (pr, pn)
        cases.append({"name": name, "command": cmd, "checks": ch})
    return cases


def line_cases():
    cases = []
    for pr, brackets in (("lma-100k", {5e5: (2.5e6, 3.2e6), 2e6: (3.2e6, 4.0e6),
                                       8e6: (6.0e6, 7.2e6)}),
                         ("lma-200k", {5e5: (2.5e6, 3.2e6), 2e6: (3.0e6, 3.8e6),
                                       8e6: (5.8e6, 6.8e6)})):
        cmd = ["critical-line", "--params", "K1x,K1y", "--preset", pr, "--format", "json"]
        m = Model(pr)
        ch = []
        for K1y, br in brackets.items():
            K, r = gh_point(m, "K1x", *br, over={"K1y": K1y})
            sel = "points/[K1y=%g]/" % K1y
            o = ("generalised Hopf point at K1y = %g: root in K1x of the l1 oracle along the "
                 "Hurwitz oracle's V_H (Illinois in mpmath)" % K1y)
            ch.append(check_value(cmd, sel + "K1x", K, o, rel=TOL_2PAR))
            ch.append(check_value(cmd, sel + "speed", r["speed"], o, rel=TOL_2PAR))
            ch.append(check_value(cmd, sel + "omega", r["omega"], o, rel=TOL_2PAR))
            print(pr, "line K1y", K1y, "K1x", mp.nstr(K, 15), "V", mp.nstr(r["speed"], 15))
        cases.append({"name": "critical_line_" + pr, "command": cmd, "checks": ch})
    return cases


if __name__ == "__main__":
    gen = "tests/golden/oracle/make_hopf_golden.py (mpmath %s, 40 digits)" % mp.__version__
    write(os.path.join(OUT, "hopf.json"), "hunting hopf: V_H, omega, l1, type, amplitude "
          "prediction for the presets", gen, hopf_cases())
    write(os.path.join(OUT, "hopf_curve.json"), "hunting hopf-curve: end points, GH points",
          gen, curve_cases())
    write(os.path.join(OUT, "critical_line.json"), "hunting critical-line: points at given K1y",
          gen, line_cases())
