"""The package's numbers are the C library's: the same values, bit for bit,
as the hunting CLI prints (%.17g in its JSON, which round-trips a double)."""

import pytest

import hunting

PRESETS = ["lma-50k", "lma-100k", "lma-200k"]


@pytest.mark.parametrize("preset", PRESETS)
def test_hopf_points_equal_cli(cli, preset):
    ref = cli("hopf", "--preset", preset)["hopf"]
    with hunting.Wheelset(preset=preset) as ws:
        h = ws.hopf(vmin=5, vmax=200)
    assert len(h) == len(ref) >= 1
    for p, r in zip(h, ref):
        assert p.speed == r["speed"]
        assert p.omega == r["omega"]
        assert p.l1 == r["l1"]
        assert p.c1_real == r["c1_real"]
        assert p.type == r["type"]
        assert p.unstable_count == r["unstable_count"]
        # the CLI prints a_y in mm per sqrt(m/s)
        assert p.amplitude_coeff[0] * 1e3 == pytest.approx(r["amplitude_y_mm_per_sqrt_mps"],
                                                           rel=1e-15)


def test_parameter_set_equal_cli(cli):
    ref = cli("hopf", "--preset", "lma-200k", "--set", "K1x=3e6", "--set", "W=8e4")["hopf"]
    ws = hunting.Wheelset(preset="lma-200k", K1x=3e6, W=8e4)
    assert ws["K1x"] == 3e6 and ws.params["W"] == 8e4
    h = ws.hopf(vmin=5, vmax=200)
    assert [p.speed for p in h] == [r["speed"] for r in ref]
    assert [p.l1 for p in h] == [r["l1"] for r in ref]


@pytest.mark.parametrize("preset", ["lma-100k", "lma-200k"])
def test_cycles_fold_speeds_equal_cli(cli, preset):
    ref = cli("cycles", "--preset", preset)
    ws = hunting.Wheelset(preset=preset)
    h = ws.hopf(vmin=5, vmax=200)
    b = ws.cycles(h, 0)   # the CLI's cycles command starts at Hopf point 0
    assert len(b) == len(ref["branch"])
    assert list(b.param) == [r["speed"] for r in ref["branch"]]
    assert list(b.period) == [r["period"] for r in ref["branch"]]
    assert list(b.stable) == [r["stable"] for r in ref["branch"]]
    assert [s.type for s in b.specials] == [s["type"] for s in ref["special"]]
    assert [s.param for s in b.specials] == [s["speed"] for s in ref["special"]]
    # the library's (and Python's) after is the index of the branch point that
    # follows the special point; the CLI's, in every format, the one it follows
    # (docs/hunting.1): one less
    assert [s.after - 1 for s in b.specials] == [s["after"] for s in ref["special"]]
    lpc = [s.param for s in b.specials if s.type == "LPC"]
    assert lpc, "the 100k and 200k branches fold"
    assert b.nonlinear_critical_speed == ref["nonlinear_critical_speed"]
    assert b.nonlinear_critical.reason == ref["nonlinear_critical_reason"]
    assert b.nonlinear_critical.branch == ref["nonlinear_critical_branch"]
    assert b.nonlinear_critical_speed in lpc
    # the CLI's amplitude is max|y| in mm: the package's amplitude in m
    assert list(b.amplitude * 1e3) == pytest.approx([r["amplitude_mm"] for r in ref["branch"]],
                                                    rel=1e-15, abs=1e-15)
    wins = [(w.start, w.end, w.start_type, w.end_type) for w in b.windows]
    assert wins == [(w["from"], w["to"], w["from_type"], w["to_type"])
                    for w in ref["stable_windows"] if w["branch"] == 0] or not ref[
        "stable_windows"]


def test_hopf_curve_equal_cli(cli):
    ref = cli("hopf-curve", "--param", "K1x", "--from", "2e6", "--to", "3e6")
    ws = hunting.Wheelset(preset="lma-100k")
    # the CLI: speeds 5..300 m/s, arclength scales 10 m/s and |to - from|
    c = ws.hopf_curve("v", "K1x", 5, 300, 2e6, 3e6, scale1=10.0, scale2=1e6)
    pts = ref["points"]
    assert len(c) == len(pts)
    assert list(c.p2) == [p["K1x"] for p in pts]
    assert list(c.p1) == [p["speed"] for p in pts]
    assert list(c.l1) == [p["l1"] for p in pts]
    assert c.p2[-1] == 3e6


def test_map_equal_cli(cli):
    ref = cli("map", "--params", "K1x,K1y", "--range1", "1e6:4e6", "--range2", "1e6:4e6",
              "--grid", "3x2", "--threads", "2")
    ws = hunting.Wheelset(preset="lma-100k")
    m = ws.map("v", "K1x", "K1y", (5, 300), (1e6, 4e6, 3), (1e6, 4e6, 2), threads=2)
    assert m.p1.shape == (2, 3) and m.failed == 0
    pts = ref["points"]
    flat_v = [None if x != x else x for x in m.p1.reshape(-1)]
    flat_l1 = [None if x != x else x for x in m.l1.reshape(-1)]
    assert flat_v == [p["speed"] for p in pts]
    assert flat_l1 == [p["l1"] for p in pts]
    assert [m.p2[i % 3] for i in range(6)] == [p["K1x"] for p in pts]
    assert [m.p3[i // 3] for i in range(6)] == [p["K1y"] for p in pts]
