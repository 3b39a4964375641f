"""Conicity objects and tools against closed forms."""

import numpy as np
import pytest

import hunting


@pytest.mark.parametrize("method", ["klingel", "regression", "harmonic"])
def test_linear_delta_r_gives_gamma(method):
    """For Delta r = 2 gamma y every method gives gamma (contact.h)."""
    gamma = 0.15
    y = np.linspace(-12.0, 12.0, 97)
    amps = [1.0, 2.0, 4.0, 6.0]
    # Klingel integrates the wavelength numerically (about 1e-11 in
    # tests/test_profiles.c); regression and harmonic are exact here
    tol = 1e-10 if method == "klingel" else 1e-12
    np.testing.assert_allclose(hunting.equivalent_conicity(y, 2 * gamma * y, amps, method),
                               gamma, rtol=tol)
    assert hunting.nonlinearity_parameter(y, 2 * gamma * y, method) == pytest.approx(0, abs=1e-10)
    c = hunting.Conicity.from_delta_r(y, 2 * gamma * y, method, max_amplitude_mm=8.0)
    np.testing.assert_allclose(c(np.array([-6e-3, 1e-3, 5e-3])), gamma, rtol=1e-10)


def test_models_evaluate():
    c = hunting.Conicity.gaussian([0.2, 0.1], [0.0, 5.0], [3.0, 2.0])
    y = 1.7e-3
    Y = 1e3 * y
    lam = 0.2 * np.exp(-(Y / 3) ** 2) + 0.1 * np.exp(-((Y - 5) / 2) ** 2)
    d1 = 1e3 * (0.2 * np.exp(-(Y / 3) ** 2) * (-2 * Y / 9)
                + 0.1 * np.exp(-((Y - 5) / 2) ** 2) * (-2 * (Y - 5) / 4))
    d = c.eval(y)
    assert d[0] == pytest.approx(lam, rel=1e-14) and d[1] == pytest.approx(d1, rel=1e-12)
    assert hunting.Conicity.constant(0.25)(np.zeros(3)).tolist() == [0.25] * 3
    s = hunting.Conicity.spline([-10, 0, 10], [0.3, 0.1, 0.3])
    assert s(0.0) == pytest.approx(0.1, rel=1e-15)
    assert set(hunting.Conicity.presets()) >= {"lma-50k", "lma-100k", "lma-200k"}
    f = hunting.Flange.deadband(9e-3, 1e7)
    assert f(np.array([5e-3, 10e-3])).tolist() == pytest.approx([0.0, 1e4])
    assert f.name == "deadband"
