"""Normal forms shared by the tests (closed forms in the tests using them)."""

import numpy as np


def bautin(x, p):
    """w' = (b1 + i) w + b2 w|w|^2 + s w|w|^4, w = x0 + i x1."""
    b1, b2, s = p
    r2 = x[0] ** 2 + x[1] ** 2
    g = b1 + b2 * r2 + s * r2 * r2
    return np.array([g * x[0] - x[1], x[0] + g * x[1]])


def bautin_jac(x, p):
    b1, b2, s = p
    r2 = x[0] ** 2 + x[1] ** 2
    g = b1 + b2 * r2 + s * r2 * r2
    dg = (2 * b2 + 4 * s * r2) * x          # d g / d x
    return np.array([[g, -1.0], [1.0, g]]) + np.outer(x, dg)
