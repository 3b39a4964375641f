"""Tutorial: the paper's Table 2, recomputed in Python.

For the three wear states (wheel profiles after 50,000, 100,000 and 200,000
km) find the linear critical speed V_H where straight running loses
stability (a Hopf bifurcation), its frequency, the first Lyapunov
coefficient l1 (supercritical: a gentle onset, subcritical: a jump), and
the nonlinear critical speed V_N from the branch of hunting cycles born at
V_H.  The paper's printed values are shown beside; its l1 column does not
follow from its printed model (see the repository's README).

Run: python3 python/examples/table2.py [PRESET...]   (default: all three)
"""

import sys

import hunting

PAPER = {  # V_H [m/s], l1, type, V_N [m/s] (None: "-")
    "lma-50k": (86.92, -1.75, "supercritical", None),
    "lma-100k": (45.37, 0.52, "subcritical", 44.75),
    "lma-200k": (40.10, 0.70, "subcritical", 38.70),
}


def main(presets=None):
    presets = presets or list(PAPER)
    print(f"{'wear state':<10} {'V_H m/s':>9} {'f Hz':>7} {'l1':>12} {'type':<14} "
          f"{'V_N m/s':>9} {'V_N is':<16} paper: V_H, l1, type, V_N")
    for preset in presets:
        p_vh, p_l1, p_type, p_vn = PAPER[preset]
        with hunting.Wheelset(preset=preset) as ws:
            # the library's study: every Hopf point, the critical one by its
            # rule (the first loss of stability), the cycles born there, V_N
            rep = ws.report(vmin=5, vmax=200)
        c, vn = rep.critical, rep.nonlinear_critical
        vn_text = f"{vn.param:9.4f}" if vn.found else f"{'-':>9}"
        paper_vn = "-" if p_vn is None else f"{p_vn:.2f}"
        print(f"{preset:<10} {c.speed:9.4f} {c.frequency:7.3f} {c.l1:12.4e} {c.type:<14} "
              f"{vn_text} {vn.reason:<16} {p_vh:.2f}, {p_l1:+.2f}, {p_type}, {paper_vn}")


if __name__ == "__main__":
    main(sys.argv[1:])
