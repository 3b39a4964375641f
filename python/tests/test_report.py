"""The report layer through the package: the README entry, closed forms of
the Bautin normal form (V_N = the fold of cycles), Stuart-Landau (V_N = V_H),
and "nothing found"."""

import numpy as np
import pytest

import hunting
from models import bautin, bautin_jac


def test_readme_entry_equals_cli(cli):
    ws = hunting.Wheelset(preset="lma-100k", K1x=3e6)
    h = ws.hopf(vmin=5, vmax=200)
    c = h.critical
    assert c is h[c.index]
    ref = cli("cycles", "--preset", "lma-100k", "--set", "K1x=3e6")
    crit = ref["hopf"][ref["hopf_index"]]
    assert (c.speed, c.l1, c.type) == (crit["speed"], crit["l1"], crit["type"])
    b = ws.cycles()
    assert b.nonlinear_critical_speed == ref["nonlinear_critical_speed"]
    assert b.nonlinear_critical.reason == ref["nonlinear_critical_reason"]
    assert b.hopf_param == c.speed


def test_report_bautin_fold_is_vn():
    """b2 = 0.3 > 0, s = -1: subcritical Hopf at b1 = 0 (l1 = 2 b2), the
    unstable cycles fold at b1 = b2^2 / (4 s) = -0.0225, |w|^2 = -b2/(2 s):
    V_N = -0.0225 (fold), hysteresis [-0.0225, 0]."""
    s = hunting.System.from_python(bautin, jac=bautin_jac,
                                   params={"b1": -0.5, "b2": 0.3, "s": -1.0}, dim=2)
    rep = s.report("b1", -0.5, 0.5, cycle_options=dict(pmin=-0.5, pmax=0.5, max_amplitude=2.0,
                                                       ntst=20, ncol=4))
    assert rep.critical is not None and abs(rep.critical.param) < 1e-12
    assert rep.critical.type == "subcritical"
    assert rep.critical.l1 == pytest.approx(0.6, rel=1e-5)
    nc = rep.nonlinear_critical
    assert nc.found and nc.reason == "fold"
    assert nc.param == pytest.approx(0.3 ** 2 / (4 * -1.0), rel=1e-8)
    assert nc.amplitude == pytest.approx(np.sqrt(0.3 / 2), rel=1e-6)
    lo, hi = rep.hysteresis
    assert lo == nc.param and hi == rep.critical.param
    assert rep.branch is not None and rep.branch.hysteresis == rep.hysteresis


def test_report_stuart_landau_supercritical():
    def sl(x, p):
        mu, = p
        r2 = x[0] ** 2 + x[1] ** 2
        return np.array([mu * x[0] - x[1] - r2 * x[0], x[0] + mu * x[1] - r2 * x[1]])

    s = hunting.System.from_python(sl, params={"mu": -0.4}, dim=2)
    rep = s.report("mu", -0.4, 0.4, cycle_options=dict(pmax=0.4, ntst=20, ncol=4))
    assert rep.critical.type == "supercritical"
    nc = rep.nonlinear_critical
    assert nc.found and nc.reason == "hopf" and nc.param == rep.critical.param
    assert rep.hysteresis is None


def test_report_nothing_found():
    ws = hunting.Wheelset(preset="lma-100k")
    rep = ws.report(vmin=5, vmax=20)            # V_H = 45.4 m/s lies outside
    assert len(rep.hopf) == 0 and rep.critical is None and rep.branch is None
    assert not rep.nonlinear_critical.found and rep.nonlinear_critical.reason == "no-hopf"
    assert rep.hysteresis is None
    assert ws.hopf(vmin=5, vmax=20).critical is None
    with pytest.raises(hunting.NotHopfError):
        ws.cycles(pmin=5, pmax=20)
