"""The built-in wheelset model, written out independently of libhunting's C code.

Everything here is typed from the model note (docs/model.md) and the paper's
Table 1 and eqs. 1-4, not from lib/: the equations of motion

    m y''   + (2 f22 / v) y'       + (K1y + W lam(y) / b) y - 2 f22 psi + Ft(y) = 0
    J psi'' + (2 f11 b^2 / v) psi' + (2 f11 b lam(y) / r0) y + (K1x b1^2 - W b lam(y)) psi = 0

(lateral creep damping with the corrected "+" sign, docs/model.md misprint 1),
state x = (y, y', psi, psi') in SI units, the Gaussian-sum conicity fits with
Y = 1000 y in mm (eqs. 2-4; the same coefficients as the presets in
lib/models/conicity.c, table hx_presets, which were checked against the paper
there) and the exponential flange law Ft(y) = 2 p1 sinh(q1 y) with
p1 = -3.906e-4 N, q1 = -1645 1/m (eq. 1; HUNTING_FLANGE_EXP_P1/Q1 in
include/hunting/flange.h).

The derivatives of every order are taken by sympy from these expressions, so
no hand-written Jacobian or tensor of the library is reused.  Offline only:
needs python3-sympy and python3-mpmath (Debian).
"""
import sympy as sp
import mpmath as mp

# Table 1 of the paper (SI).
TABLE1 = {
    "m": 1780, "J": 967, "r0": sp.Rational(43, 100), "b": sp.Rational(7465, 10000),
    "b1": 1, "K1x": 2 * 10**6, "K1y": 2 * 10**6, "f11": sp.Rational(3, 2) * 10**6,
    "f22": sp.Rational(3, 2) * 10**6, "W": 7 * 10**4, "lam_scale": 1,
}

# Gaussian fits, lam(Y) = sum a exp(-((Y - c)/s)^2), Y in mm (paper eqs. 2-4,
# docs/model.md table; the same numbers as hx_presets in lib/models/conicity.c).
PRESETS = {
    "lma-50k": [(1.247, 11.53, 0.5677), (0.007813, -13.52, 0.03744), (2.67, -11.5, 0.3715),
                (-0.2026, -5.154, 4.405), (0.3391, -9.564, 10.3), (0.2561, 9.509, 2.857)],
    "lma-100k": [(0.6132, 11.77, 0.4409), (0.6142, -11.77, 0.4399), (0.271, -33.61, 2646)],
    "lma-200k": [(0.545, -11.77, 0.4844), (0.5451, 11.77, 0.4839), (0.34, 34.93, 3417)],
}

P1 = sp.Rational(-3906, 10**7)  # N
Q1 = sp.Integer(-1645)         # 1/m

y, dy, psi, dpsi, v = sp.symbols("y dy psi dpsi v", real=True)
X = [y, dy, psi, dpsi]
PNAMES = ["m", "J", "r0", "b", "b1", "K1x", "K1y", "f11", "f22", "W", "lam_scale"]
PSYM = {k: sp.Symbol(k, real=True) for k in PNAMES}


def _exact(x):
    """A decimal literal as an exact rational (so mpmath sees the printed value)."""
    return sp.Rational(repr(x))


def conicity_expr(preset):
    Y = 1000 * y
    return sum(_exact(a) * sp.exp(-((Y - _exact(c)) / _exact(s)) ** 2)
               for a, c, s in PRESETS[preset])


def rhs_expr(preset, flange=True):
    p = PSYM
    lam = p["lam_scale"] * conicity_expr(preset)
    ft = P1 * sp.exp(Q1 * y) - P1 * sp.exp(-Q1 * y) if flange else 0
    f2 = -((2 * p["f22"] / v) * dy + (p["K1y"] + p["W"] * lam / p["b"]) * y
           - 2 * p["f22"] * psi + ft) / p["m"]
    f4 = -((2 * p["f11"] * p["b"] ** 2 / v) * dpsi + (2 * p["f11"] * p["b"] * lam / p["r0"]) * y
           + (p["K1x"] * p["b1"] ** 2 - p["W"] * p["b"] * lam) * psi) / p["J"]
    return [dy, f2, dpsi, f4]


class Model:
    """f, its Jacobian, d/dv of the Jacobian, and the second and third
    derivative tensors of f at x = 0, as mpmath functions of (v, params)."""

    def __init__(self, preset, flange=True):
        self.preset = preset
        f = rhs_expr(preset, flange)
        args = [v] + [PSYM[k] for k in PNAMES]
        jac = [[sp.diff(fi, xj) for xj in X] for fi in f]
        at0 = {s: 0 for s in X}
        self._A = sp.lambdify(args, sp.Matrix(jac).subs(at0), "mpmath")
        self._Av = sp.lambdify(args, sp.Matrix(jac).diff(v).subs(at0), "mpmath")
        d2 = [[[sp.diff(fi, xj, xk).subs(at0) for xk in X] for xj in X] for fi in f]
        d3 = [[[[sp.diff(fi, xj, xk, xl).subs(at0) for xl in X] for xk in X] for xj in X]
              for fi in f]
        self._d2 = sp.lambdify(args, d2, "mpmath")
        self._d3 = sp.lambdify(args, d3, "mpmath")
        self._f = sp.lambdify([X] + args, f, "mpmath")
        self._jacx = sp.lambdify([X] + args, jac, "mpmath")

    @staticmethod
    def params(**over):
        """Table 1 with overrides, as mpf (decimal literals read exactly)."""
        p = dict(TABLE1)
        p.update(over)
        out = []
        for k in PNAMES:
            if isinstance(p[k], mp.mpf):
                out.append(p[k])
                continue
            r = sp.Rational(repr(p[k])) if isinstance(p[k], float) else sp.Rational(p[k])
            out.append(mp.mpf(int(r.p)) / int(r.q))
        return out

    def A(self, vv, par):
        return mp.matrix(self._A(vv, *par))

    def Av(self, vv, par):
        return mp.matrix(self._Av(vv, *par))

    def d2(self, vv, par):
        return self._d2(vv, *par)

    def d3(self, vv, par):
        return self._d3(vv, *par)

    def f(self, x, vv, par):
        return self._f(list(x), vv, *par)

    def jac(self, x, vv, par):
        return self._jacx(list(x), vv, *par)


def lam0(preset):
    """lam(0) = sum a exp(-(c/s)^2), in mpmath."""
    return mp.fsum(mp.mpf(repr(a)) * mp.exp(-(mp.mpf(repr(c)) / mp.mpf(repr(s))) ** 2)
                   for a, c, s in PRESETS[preset])
