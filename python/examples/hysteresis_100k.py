"""Tutorial: the cycle diagram of the 100,000 km wheels and its hysteresis.

The branch of hunting cycles born at the Hopf point V_H folds back below
V_H: between the lowest fold V_N and V_H straight running is stable, but a
large enough disturbance leads to hunting.  The picture shows the stable
(solid) and unstable (dashed) cycles, the folds (LPC) and the hysteresis
window.  A simulation at a speed inside the window checks it: started on
the stable large cycle the wheelset keeps hunting.

Run: python3 python/examples/hysteresis_100k.py [PICTURE.png]
"""

import sys

import numpy as np

import hunting


def main(picture="bifurcation-100k.png"):
    ws = hunting.Wheelset(preset="lma-100k")
    rep = ws.report(vmin=5, vmax=200)          # the library's study of the speed
    hopf, b = rep.critical, rep.branch
    print(f"V_H = {hopf.speed:.4f} m/s ({hopf.type}, l1 = {hopf.l1:.4e})")
    for sp in b.specials:
        print(f"{sp.type} at {sp.param:.4f} m/s, amplitude {sp.amplitude * 1e3:.3f} mm")
    hyst = rep.hysteresis
    if hyst is None:
        print("no hysteresis: no stable cycle below V_H")
        return
    vn, vh = hyst
    print(f"V_N = {vn:.4f} m/s: hysteresis between {vn:.4f} and {vh:.4f} m/s")

    # a stable cycle inside the window, and a simulation started on it
    v = 0.5 * (vn + vh)
    i = int(np.argmin(np.where(b.stable & (b.amplitude > 5e-3), np.abs(b.param - v), np.inf)))
    ws["v"] = float(b.param[i])
    period = float(b.period[i])
    tr = ws.simulate(b.state[i], t1=20 * period, samples=400)
    amp_end = np.max(np.abs(tr.x[-100:, 0]))
    print(f"simulated 20 periods at {b.param[i]:.3f} m/s from the stable cycle "
          f"(max|y| {b.amplitude[i] * 1e3:.3f} mm): max|y| at the end {amp_end * 1e3:.3f} mm")

    try:
        import matplotlib
        matplotlib.use("Agg")
        import hunting.plot as hp
    except ImportError:
        print("matplotlib not installed: no picture")
        return
    ax = hp.bifurcation_diagram(b, hopf=hopf)
    ax.set_xlim(35, 60)
    ax.set_title("lma-100k: hunting cycles and hysteresis")
    ax.figure.savefig(picture, dpi=100)
    print(f"picture: {picture}")


if __name__ == "__main__":
    main(*sys.argv[1:2])
