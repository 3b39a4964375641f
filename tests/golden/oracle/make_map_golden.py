#!/usr/bin/python3
"""Writes tests/golden/map.json: V_H and l1 of `hunting map` at nine cells of a
(K1x, f11) grid for lma-200k, from the oracles of hopf_oracle.py (Hurwitz
determinant; Kuznetsov's formula in mpmath).  f11 != f22 there, so omega
depends on the conicity and the closed form's lam term is exercised.
Offline:  cd tests/golden/oracle && /usr/bin/python3 make_map_golden.py"""
import os
import mpmath as mp

from hopf_oracle import Model, hopf_point
from golden_json import check_value, write
from make_hopf_golden import HURWITZ, KUZ, TOL_SPEED, TOL_L1, OUT

PRESET = "lma-200k"
CMD = ["map", "--params", "K1x,f11", "--range1", "1e6:5e6", "--range2", "0.5e6:3e6",
       "--grid", "9x7", "--preset", PRESET, "--threads", "1", "--format", "json"]


def main():
    m = Model(PRESET)
    ch = []
    for K1x in (1e6, 3e6, 5e6):
        for j in (0, 3, 6):
            f11 = 0.5e6 + j * (2.5e6 / 6)   # the grid value, as the tool forms it
            sel = "points/[K1x=%.17g,f11=%.17g]/" % (K1x, f11)
            r = hopf_point(m, Model.params(K1x=K1x, f11=f11), 5, 300)
            if r is None:
                ch.append({"field": sel + "speed", "json_type": "NULL",
                           "oracle": "Hurwitz determinant: no sign change in [5, 300] m/s "
                           "(400 speeds scanned)", "command": "hunting " + " ".join(CMD)})
                print(K1x, f11, "none")
                continue
            ch.append(check_value(CMD, sel + "speed", r["speed"], HURWITZ % "the same digits",
                                  rel=TOL_SPEED))
            ch.append(check_value(CMD, sel + "l1", r["l1"], KUZ % "l1 = Re(c)/(2 omega)",
                                  rel=TOL_L1))
            print(K1x, f11, mp.nstr(r["speed"], 17), mp.nstr(r["l1"], 17))
    write(os.path.join(OUT, "map.json"), "hunting map: V_H and l1 at nine grid cells", 
          "tests/golden/oracle/make_map_golden.py (mpmath %s, 40 digits)" % mp.__version__,
          [{"name": "map_" + PRESET + "_K1x_f11", "command": CMD, "checks": ch}])


if __name__ == "__main__":
    main()
