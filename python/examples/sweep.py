"""Tutorial: a parameter sweep - how the primary yaw stiffness K1x moves the
critical speeds of the 200,000 km wheels.

A loop over K1x, one wheelset each, the Hopf speed V_H, its type and the
nonlinear critical speed V_N; the table is also written as CSV.

Run: python3 python/examples/sweep.py [--quick] [OUT.csv]
"""

import csv
import sys

import numpy as np

import hunting


def main(argv):
    quick = "--quick" in argv
    out = next((a for a in argv if not a.startswith("--")), None)
    k1x_values = np.linspace(1.5e6, 3.5e6, 3 if quick else 9)
    rows = []
    print(f"{'K1x MN/m':>9} {'V_H m/s':>9} {'l1':>12} {'type':<14} {'V_N m/s':>9}")
    for k1x in k1x_values:
        with hunting.Wheelset(preset="lma-200k", K1x=k1x) as ws:
            try:
                rep = ws.report(vmin=5, vmax=200)
            except hunting.HuntingError as e:      # keep the sweep going, say why
                print(f"{k1x / 1e6:9.3f}  failed: {e}")
                continue
        p = rep.critical
        if p is None:
            print(f"{k1x / 1e6:9.3f}  no loss of stability below 200 m/s")
            continue
        vn = rep.nonlinear_critical_speed
        vn_text = f"{vn:9.4f}" if vn is not None else f"{'-':>9}"
        print(f"{k1x / 1e6:9.3f} {p.speed:9.4f} {p.l1:12.4e} {p.type:<14} {vn_text}")
        rows.append((k1x, p.speed, p.l1, p.type, vn))
    if out:
        with open(out, "w", newline="") as f:
            w = csv.writer(f)
            w.writerow(["K1x", "V_H", "l1", "type", "V_N"])
            w.writerows([(k, repr(v), repr(l), t, "" if n is None else repr(n))
                         for k, v, l, t, n in rows])
        print(f"table: {out}")


if __name__ == "__main__":
    main(sys.argv[1:])
