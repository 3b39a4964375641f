"""Two-parameter analyses: a Python Bautin normal form against its closed
forms, the wheelset's critical line against the CLI bit for bit."""

import numpy as np
import pytest

import hunting
from models import bautin, bautin_jac

S = -1.0


@pytest.fixture
def bautin_system():
    return hunting.System.from_python(bautin, jac=bautin_jac,
                                      params={"b1": 0.0, "b2": -0.3, "s": S}, dim=2)


def test_bautin_hopf_curve_gh(bautin_system):
    c = bautin_system.hopf_curve("b1", "b2", -1.0, 1.0, -0.3, 0.4)
    assert c.kind == "hopf" and c.names == ("b1", "b2")
    np.testing.assert_allclose(c.p1, 0.0, atol=1e-12)        # the Hopf curve is b1 = 0
    assert c.p2[0] == -0.3 and c.p2[-1] == 0.4
    np.testing.assert_allclose(c.omega, 1.0, rtol=1e-10)
    # l1 = b2 (Kuznetsov: Re c1 / omega with c1 = b2 on |q| = 1/sqrt 2 ... : 2 b2)
    np.testing.assert_allclose(c.l1, 2 * c.p2, rtol=1e-5, atol=1e-9)
    gh = c.special("GH")
    assert len(gh) == 1
    # B and C are central differences of the Python Jacobian (h = eps^(1/3)): the
    # GH point to ~1e-9 (measured 3.1e-10); 1e-10 needs analytic B and C (tests/test_twopar.c)
    assert abs(gh[0].p2) < 1e-8 and abs(gh[0].p1) < 1e-12
    assert gh[0].l2 == pytest.approx(4 * S, rel=1e-3)   # l2 = 4 s (hopf.h); FD 4th/5th derivatives


def test_bautin_fold_curve_closed_form(bautin_system):
    """Folds of cycles from the GH point: b1 = b2^2 / (4 s), |w|^2 = -b2 / (2 s)."""
    hc = bautin_system.hopf_curve("b1", "b2", -1.0, 1.0, -0.3, 0.4)
    # a coarser mesh than the default (60 x 5) keeps the Python callbacks few:
    # the collocation error stays far below the tolerances (measured 2e-11)
    fc = bautin_system.fold_curve(hc, gh=0, p2_to=0.5, npts=5, rtol=1e-12, ntst=20, ncol=4)
    # npts bounds the step in p2 (at most 0.5 / 5): at least 6 points, the
    # last one exactly at p2_to (since the fold curve is a continuation)
    assert fc.kind == "fold" and len(fc) >= 6
    assert fc.p2[-1] == pytest.approx(0.5, abs=1e-12)
    assert np.all(np.diff(fc.p2) <= (0.5 - fc.p2[0]) / 5 * (1 + 1e-12))
    assert abs(fc.p1[0]) < 1e-10 and abs(fc.p2[0]) < 1e-8 and fc.amplitude[0] == 0
    b2 = fc.p2[1:]
    np.testing.assert_allclose(fc.p1[1:], b2 ** 2 / (4 * S), rtol=1e-8)
    np.testing.assert_allclose(fc.amplitude[1:], np.sqrt(-b2 / (2 * S)), rtol=1e-6)
    np.testing.assert_allclose(fc.omega[1:], 1.0, rtol=1e-8)
    # towards the supercritical side there is no fold: the curve is the GH point alone
    assert len(bautin_system.fold_curve(hc, gh=0, p2_to=-0.2, npts=3, ntst=20, ncol=4)) == 1
    with pytest.raises(ValueError, match="GH point"):
        bautin_system.fold_curve(hc, gh=1)


def test_critical_line_equal_cli(cli):
    ref = cli("critical-line", "--params", "K1x,K1y")
    lo1, hi1 = ref["ranges"]["K1x"]
    lo2, hi2 = ref["ranges"]["K1y"]
    ws = hunting.Wheelset(preset="lma-100k")
    ws["K1y"] = ref["from"]         # the line starts at the system's K1y (hunting_critical_line)
    c = ws.critical_line("v", "K1x", "K1y", (5, 300), (lo1, hi1), (lo2, hi2))
    assert c.kind == "critical-line" and c.names == ("v", "K1x", "K1y")
    pts = ref["points"]
    assert len(pts) >= 5 and len(c) >= len(pts)
    # the CLI keeps the part of the line with the speed inside its range around
    # the start point: a contiguous run of the library's points, bit for bit
    k = list(c.p2).index(pts[0]["K1x"])
    assert list(c.p2[k:k + len(pts)]) == [p["K1x"] for p in pts]
    assert list(c.p3[k:k + len(pts)]) == [p["K1y"] for p in pts]
    assert list(c.p1[k:k + len(pts)]) == [p["speed"] for p in pts]
    assert list(c.omega[k:k + len(pts)]) == [p["omega"] for p in pts]
    np.testing.assert_allclose(c.l1, 0.0, atol=1e-9)   # a critical line: l1 = 0 along it
