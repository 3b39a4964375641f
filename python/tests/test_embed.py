"""Conicity and flange laws written in Python (the library's callback laws)
against the built-in laws, their exceptions, and parameter units."""

import numpy as np
import pytest

import hunting


def _law(model, nder):
    return lambda y: model.eval(y)[: nder + 1]


@pytest.mark.parametrize("nder", [3, 1, 0])
def test_python_conicity_equals_builtin(nder):
    ref = hunting.Wheelset(preset="lma-100k").hopf()[0]
    fit = hunting.Conicity.preset("lma-100k")
    law = hunting.Conicity.from_python(_law(fit, nder), nder=nder)
    np.testing.assert_array_equal(law.eval(2e-3)[: nder + 1], fit.eval(2e-3)[: nder + 1])
    ws = hunting.Wheelset(conicity=law)
    p = ws.hopf()[0]
    # V_H needs lam(0) alone: the same bits; l1 needs lam'(0), lam''(0):
    # exact with nder >= 2, finite differences otherwise (conicity.h: 5e-12
    # relative from lam', 4e-5 from values alone for this fit)
    assert p.speed == ref.speed
    tol = {3: 0.0, 1: 1e-11, 0: 1e-4}[nder]
    assert p.l1 == pytest.approx(ref.l1, rel=tol, abs=0)


def test_python_flange_equals_builtin():
    ref = hunting.Wheelset(preset="lma-200k").hopf()[0]
    exp = hunting.Flange("exponential")
    ws = hunting.Wheelset(preset="lma-200k", flange=hunting.Flange.from_python(_law(exp, 3),
                                                                               nder=3))
    p = ws.hopf()[0]
    assert (p.speed, p.l1) == (ref.speed, ref.l1)


def test_python_law_exception_surfaces():
    calls = {"n": 0}

    def lam(y):
        calls["n"] += 1
        if calls["n"] > 3:
            raise ArithmeticError("conicity table ran out")
        return 0.2

    law = hunting.Conicity.from_python(lam)
    ws = hunting.Wheelset(conicity=law)
    with pytest.raises(ArithmeticError, match="ran out"):
        ws.hopf()
    c2 = ws.copy()                   # copies evaluate the same Python law
    with pytest.raises(ArithmeticError):
        c2.hopf()
    with pytest.raises(ValueError, match="expected 2"):
        hunting.Conicity.from_python(lambda y: [0.1, 0.0, 0.0], nder=1).eval(0.0)


def test_param_units():
    u = hunting.Wheelset().param_units
    assert u["v"] == "m/s" and u["K1x"] == "N/m" and u["m"] == "kg"
    s = hunting.System.from_python(lambda x, p: -x, params={"k": 1.0, "c": 2.0}, dim=1,
                                   units={"k": "1/s"})
    assert s.param_units == {"k": "1/s", "c": ""}


def test_callback_status_of_a_cancel():
    ws = hunting.Wheelset(preset="lma-100k")
    h = ws.hopf()
    with pytest.raises(hunting.CancelledError) as ei:
        ws.cycles(h, 0, progress=lambda f, n: n < 3)
    assert ei.value.callback_status == 1    # the value the package's progress trampoline returned
