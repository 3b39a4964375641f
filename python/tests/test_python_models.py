"""Models written in Python against closed forms and an independent numpy
computation, through the C callback interface."""

import numpy as np
import pytest

import hunting


def stuart_landau(x, p):
    """w' = (mu + i w0) w + (a + i b) w |w|^2, w = x0 + i x1."""
    mu, w0, a, b = p
    r2 = x[0] ** 2 + x[1] ** 2
    return np.array([mu * x[0] - w0 * x[1] + r2 * (a * x[0] - b * x[1]),
                     w0 * x[0] + mu * x[1] + r2 * (b * x[0] + a * x[1])])


def stuart_landau_jac(x, p):
    mu, w0, a, b = p
    r2 = x[0] ** 2 + x[1] ** 2
    m = np.array([[a, -b], [b, a]])
    mx = m @ x
    return np.array([[mu, -w0], [w0, mu]]) + r2 * m + 2.0 * np.outer(mx, x)


# Stuart-Landau: Hopf at mu = 0 with omega = w0, and on the normal-form
# coordinates of hopf.h (x = z q + conj(z q), |q| = 1) c1 = 2 (a + i b):
# c1_real = 2 a, l1 = 2 a / w0 (the same oracle as tests/test_hopf.c).
SL_CASES = [(1.0, -1.0, 0.0), (2.5, 0.7, -0.3), (0.3, -2.0, 5.0)]


@pytest.mark.parametrize("w0,a,b", SL_CASES)
@pytest.mark.parametrize("with_jac", [False, True])
def test_stuart_landau_closed_form(w0, a, b, with_jac):
    s = hunting.System.from_python(stuart_landau, jac=stuart_landau_jac if with_jac else None,
                                   params={"mu": -0.37, "w0": w0, "a": a, "b": b}, dim=2)
    h = s.hopf("mu", -0.37, 0.5)
    assert len(h) == 1
    p = h[0]
    # the documented accuracies: a finite-difference Jacobian is good to
    # ~1e-10, l1 from finite-difference B and C to 1e-5 (hopf.h, system.h)
    assert abs(p.param) <= (1e-12 if with_jac else 1e-9)
    assert p.omega == pytest.approx(w0, rel=1e-10 if with_jac else 1e-9)
    assert p.l1 == pytest.approx(2 * a / w0, rel=1e-5)
    assert p.c1_real == pytest.approx(2 * a, rel=1e-5)
    assert p.type == ("supercritical" if a < 0 else "subcritical")
    assert p.transversality == pytest.approx(1.0, rel=1e-6)   # d mu / d mu


SIGMA, BETA = 10.0, 8.0 / 3.0
R_HOPF = SIGMA * (SIGMA + BETA + 3) / (SIGMA - BETA - 1)   # = 470/19


def lorenz(x, p):
    s, r, b = p
    return np.array([s * (x[1] - x[0]), x[0] * (r - x[2]) - x[1], x[0] * x[1] - b * x[2]])


def lorenz_jac(x, p):
    s, r, b = p
    return np.array([[-s, s, 0.0], [r - x[2], -1.0, -x[0]], [x[1], x[0], -b]])


def lorenz_l1_numpy(r):
    """l1 (Kuznetsov) of the Lorenz Hopf point at C+ by the standard formula,
    in numpy alone: B(u, v) = (0, -(u0 v2 + u2 v0), u0 v1 + u1 v0), C = 0."""
    xe = np.sqrt(BETA * (r - 1))
    x = np.array([xe, xe, r - 1])
    A = lorenz_jac(x, (SIGMA, r, BETA))
    lam, V = np.linalg.eig(A)
    k = np.argmin(np.abs(lam.real) + (lam.imag <= 0))
    om = lam[k].imag
    q = V[:, k] / np.linalg.norm(V[:, k])
    lamT, W = np.linalg.eig(A.T)
    kp = np.argmin(np.abs(lamT - (-1j * om)))
    pv = W[:, kp]
    pv = pv / np.conj(np.vdot(pv, q))          # <p, q> = 1, <u, v> = sum conj(u) v

    def B(u, v):
        return np.array([0, -(u[0] * v[2] + u[2] * v[0]), u[0] * v[1] + u[1] * v[0]])

    qb = np.conj(q)
    c = (-2 * np.vdot(pv, B(q, np.linalg.solve(A, B(q, qb))))
         + np.vdot(pv, B(qb, np.linalg.solve(2j * om * np.eye(3) - A, B(q, q)))))
    return c.real / (2 * om), om


@pytest.mark.parametrize("with_jac", [False, True])
def test_lorenz_hopf_point(with_jac):
    s = hunting.System.from_python(lorenz, jac=lorenz_jac if with_jac else None,
                                   params={"sigma": SIGMA, "r": 20.0, "beta": BETA}, dim=3)
    x0 = [np.sqrt(BETA * 19), np.sqrt(BETA * 19), 19.0]   # C+ at r = 20
    h = s.hopf("r", 20.0, 30.0, x0=x0)
    assert len(h) == 1
    p = h[0]
    assert R_HOPF == pytest.approx(470 / 19, rel=1e-15)
    assert p.param == pytest.approx(470 / 19, rel=1e-12 if with_jac else 1e-9)
    l1_ref, om_ref = lorenz_l1_numpy(470 / 19)
    assert p.omega == pytest.approx(om_ref, rel=1e-9)
    # characteristic polynomial at C+: l^3 + (s + b + 1) l^2 + b (r + s) l + 2 b s (r - 1);
    # at the Hopf point omega^2 = b (r_H + s) = 1760/19
    assert p.omega ** 2 == pytest.approx(BETA * (470 / 19 + SIGMA), rel=1e-9)
    assert l1_ref > 0 and p.type == "subcritical"    # the Lorenz Hopf point is subcritical
    assert p.l1 == pytest.approx(l1_ref, rel=1e-5)
    assert p.unstable_count == 0
    np.testing.assert_allclose(p.state, [np.sqrt(BETA * (470 / 19 - 1))] * 2 + [470 / 19 - 1],
                               rtol=1e-9)


def test_python_jacobian_layout():
    """jac(x, p)[i, j] = d f_i / d x_j goes to the library column-major."""
    s = hunting.System.from_python(lorenz, jac=lorenz_jac,
                                   params={"sigma": SIGMA, "r": 28.0, "beta": BETA}, dim=3)
    x = np.array([1.0, 2.0, 3.0])
    np.testing.assert_array_equal(s.jacobian(x), lorenz_jac(x, (SIGMA, 28.0, BETA)))
    fd = hunting.System.from_python(lorenz, params={"sigma": SIGMA, "r": 28.0, "beta": BETA},
                                    dim=3)
    np.testing.assert_allclose(fd.jacobian(x), lorenz_jac(x, (SIGMA, 28.0, BETA)), atol=1e-8)
    np.testing.assert_array_equal(s.rhs(x), lorenz(x, (SIGMA, 28.0, BETA)))


def test_stuart_landau_cycles_radius():
    """The Stuart-Landau cycle at mu > 0 (a < 0) is the circle |w| = sqrt(-mu/a)
    with period 2 pi / (w0 - b mu / a)."""
    w0, a, b = 1.0, -1.0, 0.5
    s = hunting.System.from_python(stuart_landau, jac=stuart_landau_jac,
                                   params={"mu": -0.3, "w0": w0, "a": a, "b": b}, dim=2)
    h = s.hopf("mu", -0.3, 0.3)
    br = s.cycles(h, 0, pmax=0.25, max_points=60, ntst=20)
    assert len(br) > 5 and br.param.max() > 0.05
    mu = br.param[1:]
    np.testing.assert_allclose(br.xmax[1:, 0], np.sqrt(-mu / a), rtol=1e-8)
    np.testing.assert_allclose(br.period[1:], 2 * np.pi / (w0 - b * mu / a), rtol=1e-8)
    assert br.stable[1:].all()
    rec = br.records()
    assert rec.shape == (len(br),) and (rec["param"] == br.param).all() and rec["stable"].all()
    # supercritical: no cycle below mu = 0, stable cycles from the Hopf point on
    nc = br.nonlinear_critical
    assert nc.found and nc.reason == "hopf" and nc.param == h[0].param and nc.amplitude == 0
    assert br.hysteresis is None


def test_simulate_python_model():
    """x' = -x (mu = -1 Stuart-Landau without cubic term): exp decay."""
    s = hunting.System.from_python(stuart_landau, params={"mu": -1.0, "w0": 0.0, "a": 0.0,
                                                         "b": 0.0}, dim=2)
    tr = s.simulate([1.0, 0.5], t1=2.0, samples=11, rtol=1e-11, atol=1e-14)
    np.testing.assert_allclose(tr.t, np.linspace(0, 2, 11))
    np.testing.assert_allclose(tr.x[:, 0], np.exp(-tr.t), rtol=1e-8)
    np.testing.assert_allclose(tr.x[:, 1], 0.5 * np.exp(-tr.t), rtol=1e-8)


def test_map_of_python_model_on_threads():
    """hunting_map calls the Python callbacks from its worker threads: the
    Stuart-Landau map over (w0, a) has its Hopf point at mu = 0 and
    l1 = 2 a / w0 in every cell; a callback exception in a worker surfaces."""
    s = hunting.System.from_python(stuart_landau, jac=stuart_landau_jac,
                                   params={"mu": -0.3, "w0": 1.0, "a": -1.0, "b": 0.2}, dim=2)
    m = s.map("mu", "w0", "a", (-0.3, 0.4), (0.5, 2.0, 4), (-1.0, -0.2, 3), threads=2)
    assert m.failed == 0 and m.p1.shape == (3, 4)
    np.testing.assert_allclose(m.p1, 0.0, atol=1e-12)
    w0, a = np.meshgrid(m.p2, m.p3)
    np.testing.assert_allclose(m.l1, 2 * a / w0, rtol=1e-5)

    def bad(x, p):
        if p[1] > 1.9:
            raise FloatingPointError("w0 too large")
        return stuart_landau(x, p)

    s2 = hunting.System.from_python(bad, params={"mu": -0.3, "w0": 1.0, "a": -1.0, "b": 0.2},
                                    dim=2)
    with pytest.raises(FloatingPointError, match="w0 too large"):
        s2.map("mu", "w0", "a", (-0.3, 0.4), (0.5, 2.0, 4), (-1.0, -0.2, 3), threads=2)
