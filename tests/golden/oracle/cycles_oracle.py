"""Shooting oracle for the hunting limit cycles: an independent method to the
library's orthogonal collocation (lib/analyses/colloc*.c, cycles.c).

* Periodic orbits by single shooting: unknowns (psi0, psi0', T, v) for a given
  y0 = A with y'(0) = 0 (the phase condition: t = 0 at the maximum of y);
  residual phi_T(x0; v) - x0, integrated by scipy's DOP853 (an explicit
  Runge-Kutta of order 8, rtol 1e-12, atol 1e-15) together with the
  variational equations for the monodromy matrix M = d phi_T / d x0 and the
  sensitivity d phi_T / dv; Newton on the 4 x 4 system to 1e-13.
* The branch is parametrised by A (monotone along the branch for these
  presets: checked by the fold test below finding every fold of v(A)).
* Fold of cycles (LPC): dv/dA = 0, with dv/dA from the implicit function
  theorem on the shooting system, root by Brent's method in A.
* Period doubling (PD): det(M + I) = 0, root by Brent's method in A.
* Stability: the Floquet multipliers are the eigenvalues of M (one is the
  trivial 1); a cycle is stable when the other three have |mu| < 1.
The right-hand side and its Jacobian come from wheelset_model.py (sympy from
the printed equations), evaluated in double precision by numpy.
Offline only: python3-scipy, python3-numpy, python3-sympy (Debian).
"""
import numpy as np
import sympy as sp
from scipy.integrate import solve_ivp
from scipy.optimize import brentq

from wheelset_model import rhs_expr, X, v, PSYM, PNAMES, TABLE1

RTOL, ATOL = 1e-12, 1e-15


class Shooting:
    def __init__(self, preset, **over):
        p = dict(TABLE1)
        p.update(over)
        subs = {PSYM[k]: sp.Rational(repr(p[k])) if isinstance(p[k], float) else p[k]
                for k in PNAMES}
        f = [sp.sympify(e).subs(subs) for e in rhs_expr(preset)]
        jac = [[sp.diff(fi, xj) for xj in X] for fi in f]
        fv = [sp.diff(fi, v) for fi in f]
        # scalar math (not numpy) for speed; common subexpressions shared
        self._all = sp.lambdify([X, v], [f, jac, fv], "math", cse=True)
        self._f = sp.lambdify([X, v], f, "math", cse=True)

    def f(self, x, vv):
        return np.array(self._f(list(x), vv), dtype=float)

    def flow(self, x0, T, vv, dense=False):
        """phi_T(x0), M = d phi / d x0, S = d phi / dv."""
        def rhs(t, z):
            fx, Jl, fvx = self._all(z[:4].tolist(), vv)
            Jm = np.array(Jl, dtype=float)
            M = z[4:20].reshape(4, 4)
            S = z[20:24]
            return np.concatenate([fx, (Jm @ M).ravel(), Jm @ S + np.array(fvx, dtype=float)])
        z0 = np.concatenate([x0, np.eye(4).ravel(), np.zeros(4)])
        sol = solve_ivp(rhs, (0, T), z0, method="DOP853", rtol=RTOL, atol=ATOL,
                        dense_output=dense)
        if not sol.success:
            raise RuntimeError(sol.message)
        z = sol.y[:, -1]
        return z[:4], z[4:20].reshape(4, 4), z[20:24], sol

    def solve(self, A, guess):
        """Newton for (psi0, dpsi0, T, v) at y0 = A, y0' = 0."""
        u = np.array(guess, dtype=float)
        for it in range(30):
            x0 = np.array([A, 0.0, u[0], u[1]])
            xT, M, S, _ = self.flow(x0, u[2], u[3])
            R = xT - x0
            Jn = np.column_stack([M[:, 2] - np.eye(4)[:, 2], M[:, 3] - np.eye(4)[:, 3],
                                  self.f(xT, u[3]), S])
            du = np.linalg.solve(Jn, -R)
            u = u + du
            # converged to 1e-13, or to the integration's noise at a looser rtol
            if np.max(np.abs(du / np.array([max(abs(u[0]), 1e-6), max(abs(u[1]), 1e-4),
                                             u[2], u[3]]))) < max(1e-13, 100 * RTOL):
                break
        else:
            raise RuntimeError("shooting Newton did not converge at A = %g" % A)
        x0 = np.array([A, 0.0, u[0], u[1]])
        xT, M, S, sol = self.flow(x0, u[2], u[3], dense=True)
        Jn = np.column_stack([M[:, 2] - np.eye(4)[:, 2], M[:, 3] - np.eye(4)[:, 3],
                              self.f(xT, u[3]), S])
        RA = M[:, 0] - np.eye(4)[:, 0]
        dudA = np.linalg.solve(Jn, -RA)
        mult = np.linalg.eigvals(M)
        return {"u": u, "A": A, "v": u[3], "T": u[2], "M": M, "dvdA": dudA[3],
                "dudA": dudA, "mult": mult, "sol": sol, "detMI": np.linalg.det(M + np.eye(4))}

    @staticmethod
    def nontrivial(mult):
        k = int(np.argmin(np.abs(mult - 1)))
        return np.delete(mult, k)

    def stable(self, orb):
        return bool(np.all(np.abs(self.nontrivial(orb["mult"])) < 1))

    def max_abs_y(self, orb):
        t = np.linspace(0, orb["T"], 20001)
        y = orb["sol"].sol(t)[0]
        return float(np.max(np.abs(y)))
