"""Tutorial: a model written in Python - the Lorenz system.

    x' = sigma (y - x),  y' = x (r - z) - y,  z' = x y - b z

The equilibrium C+ = (sqrt(b (r - 1)), sqrt(b (r - 1)), r - 1) loses
stability at r_H = sigma (sigma + b + 3) / (sigma - b - 1) (= 470/19 for
sigma = 10, b = 8/3) in a subcritical Hopf bifurcation: the unstable cycles
born there exist for r < r_H.  The library finds the Hopf point, l1 and the
cycle branch through the Python callbacks (numpy arrays in, numpy arrays
out); the Jacobian is optional (finite differences otherwise).

Run: python3 python/examples/lorenz.py
"""

import numpy as np

import hunting

SIGMA, B = 10.0, 8.0 / 3.0


def lorenz(x, p):
    sigma, r, b = p
    return np.array([sigma * (x[1] - x[0]), x[0] * (r - x[2]) - x[1], x[0] * x[1] - b * x[2]])


def lorenz_jacobian(x, p):
    sigma, r, b = p
    return np.array([[-sigma, sigma, 0.0], [r - x[2], -1.0, -x[0]], [x[1], x[0], -b]])


def main():
    s = hunting.System.from_python(lorenz, jac=lorenz_jacobian,
                                   params={"sigma": SIGMA, "r": 20.0, "b": B}, dim=3)
    c_plus = [np.sqrt(B * 19.0), np.sqrt(B * 19.0), 19.0]        # C+ at r = 20
    h = s.hopf("r", 20.0, 30.0, x0=c_plus)
    p = h[0]
    r_h = SIGMA * (SIGMA + B + 3) / (SIGMA - B - 1)
    print(f"Hopf point r_H = {p.param:.12f} (closed form {r_h:.12f}), "
          f"omega = {p.omega:.10f} (closed form {np.sqrt(B * (r_h + SIGMA)):.10f})")
    print(f"l1 = {p.l1:.6e} ({p.type})")
    br = s.cycles(h, 0, pmin=15.0, pmax=30.0, max_points=40, ntst=30, ncol=4)
    print(f"cycle branch: {len(br)} points, r from {br.param.min():.4f} to {br.param.max():.4f}, "
          f"period {br.period[0]:.4f} to {br.period[-1]:.4f}; "
          f"stable cycles: {int(br.stable[1:].sum())}")


if __name__ == "__main__":
    main()
