"""Options (the library's one options pattern) and the progress callback."""

import pytest

import hunting


def test_options_table_comes_from_the_library():
    o = hunting.Options("cycles")
    rows = {r["name"]: r for r in o.describe()}
    assert {"ntst", "ncol", "rtol", "pmin", "pmax", "max_amplitude", "pd_depth"} <= set(rows)
    assert rows["ntst"]["type"] == "int" and rows["rtol"]["type"] == "double"
    assert rows["ntst"]["value"] == rows["ntst"]["default"]
    assert rows["ntst"]["min"] <= rows["ntst"]["value"] <= rows["ntst"]["max"]
    o["ntst"] = 80
    assert o["ntst"] == 80 and isinstance(o["ntst"], int)
    with pytest.raises(hunting.HuntingRangeError):
        o["ntst"] = 1
    with pytest.raises(ValueError, match="integer"):
        o["ntst"] = 40.5
    with pytest.raises(hunting.UnknownNameError):
        o["no_such_option"] = 1
    w = hunting.Options("cycles", wheelset=True)
    assert w["max_amplitude"] == pytest.approx(15e-3) and w["pmax"] == 200.0
    for analysis in ("hopf", "cycles", "hopf-curve", "critical-line", "fold-curve", "map"):
        assert hunting.Options(analysis).names()
    with pytest.raises(ValueError):
        hunting.Options("no-such-analysis")


def test_keyword_options_equal_an_options_object():
    ws = hunting.Wheelset(preset="lma-200k")
    h = ws.hopf()
    b1 = ws.cycles(h, 0, ntst=40, max_points=30)
    with hunting.Options("cycles", wheelset=True, ntst=40, max_points=30) as o:
        b2 = ws.cycles(h, 0, options=o)
    assert list(b1.param) == list(b2.param) and len(b1) <= 30


def test_progress_counts_and_cancels():
    ws = hunting.Wheelset(preset="lma-100k")
    h = ws.hopf()
    seen = []
    b = ws.cycles(h, 0, max_points=20, progress=lambda f, n: seen.append(n))
    assert len(b) == 20 and seen == list(range(2, 21))     # after every accepted cycle
    fractions = []
    ws.hopf(progress=lambda f, n: fractions.append(f))
    assert fractions == sorted(fractions) and fractions[-1] == 1.0
    with pytest.raises(hunting.CancelledError) as ei:
        ws.cycles(h, 0, progress=lambda f, n: n < 5)       # False at 5 points: stop
    part = ei.value.result
    assert isinstance(part, hunting.CycleBranch) and len(part) == 5

    class Stop(Exception):
        pass

    def bad(f, n):
        raise Stop("enough")

    with pytest.raises(Stop, match="enough"):
        ws.hopf(progress=bad)
