"""High-precision oracles for the Hopf point, l1 and the two-parameter curves.

* V_H, omega: the Routh-Hurwitz condition on the quartic characteristic
  polynomial of the 4x4 Jacobian at y = 0, two ways that must agree:
  (a) the closed form V^2 = A B C1 C2 / (A^2 Q + B^2 m J - A B P) of
      docs/model.md with lam = lam(0) of the preset's fit and
      Ky' = K1y + W lam / b + Ft'(0), Ft'(0) = 2 p1 q1;
  (b) the Hurwitz determinant a3 a2 a1 - a3^2 a0 - a1^2 a4 = 0 of the
      characteristic polynomial of the sympy-derived Jacobian (coefficients by
      Faddeev-LeVerrier), root by bisection bracketing in mpmath.
  omega^2 = a1 / a3.  Below V_H every eigenvalue has Re < 0 (checked).
* l1: Kuznetsov's projection formula with q, p from mpmath eigenvectors,
  <q, q> = 1, <p, q> = 1 (<u, w> = sum conj(u_k) w_k), B and C the sympy
  second and third derivatives of the right-hand side at x = 0:
      c = <p, C(q,q,qbar)> - 2 <p, B(q, A^-1 B(q,qbar))>
            + <p, B(qbar, (2 i omega - A)^-1 B(q,q))>
  l1 = Re(c) / (2 omega) (Kuznetsov's book, AUTO-07p) and
  c1_real = Re(c) / 2 (MatCont).  State in SI units (y in m, psi in rad).
  Independent of lib/analyses/lyapunov*.c and of lib/models/wheelset.c.
* amplitude a_y = 2 |q_y| sqrt(|mu' / c1_real|) [mm per sqrt(m/s)], with
  mu' = Re <p, dA/dv q> (include/hunting/hopf.h's definition).
"""
import mpmath as mp

from wheelset_model import Model, lam0, TABLE1, PNAMES

mp.mp.dps = 40


def charpoly(A):
    """Coefficients [a4, a3, a2, a1, a0] of det(s I - A) (Faddeev-LeVerrier)."""
    n = A.rows
    M = mp.zeros(n, n)
    c = [mp.mpf(1)]
    I = mp.eye(n)
    for k in range(1, n + 1):
        M = A * M + c[-1] * I
        c.append(-sum((A * M)[i, i] for i in range(n)) / k)
    return c


def hurwitz(model, vv, par):
    a4, a3, a2, a1, a0 = charpoly(model.A(vv, par))
    return a3 * a2 * a1 - a3 ** 2 * a0 - a1 ** 2 * a4


def max_re(model, vv, par):
    ev = mp.eig(model.A(vv, par), left=False, right=False)
    return max(mp.re(e) for e in ev)


def hopf_speed(model, par, vmin=5, vmax=300, nscan=400):
    """Lowest v in [vmin, vmax] where the Hurwitz determinant changes sign and
    the largest real part goes through 0.  None when there is none."""
    prev_v, prev_h = None, None
    for i in range(nscan + 1):
        vv = mp.mpf(vmin) + (mp.mpf(vmax) - vmin) * i / nscan
        h = hurwitz(model, vv, par)
        if prev_h is not None and mp.sign(h) != mp.sign(prev_h):
            root = mp.findroot(lambda t: hurwitz(model, t, par), (prev_v, vv), solver="illinois",
                               tol=mp.mpf(10) ** (-35))
            if max_re(model, root * (1 - mp.mpf("1e-6")), par) < 0 < max_re(
                    model, root * (1 + mp.mpf("1e-6")), par):
                return root
        prev_v, prev_h = vv, h
    return None


def hopf_speed_closed_form(preset, par):
    p = dict(zip(PNAMES, par))
    lam = p["lam_scale"] * lam0(preset)
    ftp = 2 * mp.mpf("-3.906e-4") * mp.mpf(-1645)
    C1, C2 = 2 * p["f22"], 2 * p["f11"] * p["b"] ** 2
    Ky = p["K1y"] + p["W"] * lam / p["b"] + ftp
    Kp = p["K1x"] * p["b1"] ** 2 - p["W"] * p["b"] * lam
    m, J = p["m"], p["J"]
    A = m * C2 + J * C1
    B = C1 * Kp + C2 * Ky
    P = m * Kp + J * Ky
    Q = Ky * Kp + 4 * p["f11"] * p["f22"] * p["b"] * lam / p["r0"]
    den = A ** 2 * Q + B ** 2 * m * J - A * B * P
    return mp.sqrt(A * B * C1 * C2 / den), mp.sqrt(B / A)


def _dot(u, w):
    return mp.fsum(mp.conj(a) * b for a, b in zip(u, w))


def lyapunov(model, vv, par):
    A = model.A(vv, par)
    a4, a3, a2, a1, a0 = charpoly(A)
    om = mp.sqrt(a1 / a3)
    ev, er = mp.eig(A)
    k = min(range(4), key=lambda i: abs(ev[i] - 1j * om))
    q = [er[i, k] for i in range(4)]
    evt, ert = mp.eig(A.T)
    k2 = min(range(4), key=lambda i: abs(evt[i] + 1j * om))
    p = [ert[i, k2] for i in range(4)]
    nq = mp.sqrt(mp.re(_dot(q, q)))
    q = [x / nq for x in q]
    s = _dot(p, q)
    p = [x / mp.conj(s) for x in p]
    qb = [mp.conj(x) for x in q]
    d2, d3 = model.d2(vv, par), model.d3(vv, par)

    def B(u, w):
        return [mp.fsum(d2[i][j][l] * u[j] * w[l] for j in range(4) for l in range(4))
                for i in range(4)]

    def C(u, w, z):
        return [mp.fsum(d3[i][j][l][r] * u[j] * w[l] * z[r]
                        for j in range(4) for l in range(4) for r in range(4)) for i in range(4)]

    def solve(M, rhs):
        x = mp.lu_solve(M, mp.matrix(rhs))
        return [x[i] for i in range(4)]

    t1 = _dot(p, C(q, q, qb))
    t2 = -2 * _dot(p, B(q, solve(A, B(q, qb))))
    t3 = _dot(p, B(qb, solve(2j * om * mp.eye(4) - A, B(q, q))))
    c = t1 + t2 + t3
    dmu = mp.re(_dot(p, list(model.Av(vv, par) * mp.matrix(q))))
    c1r = mp.re(c) / 2
    return {
        "omega": om, "l1": mp.re(c) / (2 * om), "c1_real": c1r,
        "terms": (t1, t2, t3), "dmu": dmu,
        "a_y_mm": 2 * abs(q[0]) * mp.sqrt(abs(dmu / c1r)) * 1000,
        "side": "above" if -dmu / c1r > 0 else "below",
        "residual_q": mp.norm(A * mp.matrix(q) - 1j * om * mp.matrix(q)),
    }


def type_of(lres):
    t = lres["terms"]
    rc = 2 * lres["c1_real"]
    if abs(rc) <= mp.mpf("1e-9") * sum(abs(x) for x in t):
        return "degenerate"
    return "supercritical" if rc < 0 else "subcritical"


def hopf_point(model, par, vmin=5, vmax=300):
    vh = hopf_speed(model, par, vmin, vmax)
    if vh is None:
        return None
    r = lyapunov(model, vh, par)
    r["speed"] = vh
    return r


def params_with(**over):
    return Model.params(**over)
