#!/usr/bin/python3
"""Writes tests/golden/table2/expected.json: the rows examples/table2 must
print, formatted from the ORACLE values of ../hopf.json and ../cycles_P.json
(never from the program's output) with table2's printf formats, as CMake
regular expressions.  Run after make_hopf_golden.py and make_cycles_golden.py:
    cd tests/golden/oracle && /usr/bin/python3 make_table2_golden.py"""
import json
import os
import re

HERE = os.path.dirname(os.path.abspath(__file__))
OUT = os.path.dirname(HERE)

# The paper's Table 2 (printed constants, not oracles): V_H, l1, type, V_N.
PAPER = {"lma-50k": ("50,000 km", 86.92, -1.75, "supercritical", None),
         "lma-100k": ("100,000 km", 45.37, 0.52, "subcritical", 44.75),
         "lma-200k": ("200,000 km", 40.10, 0.70, "subcritical", 38.70)}


def field(cases, name, path):
    case = next(c for c in cases if c["name"] == name)
    return next(c for c in case["checks"] if c["field"] == path)


def rx(text):
    """A literal as a CMake regex, runs of blanks as ' +'."""
    out = re.sub(r"([.*+?^$|()\[\]\\])", r"\\\1", text)
    return re.sub(r" +", " +", out)


def main():
    hopf = json.load(open(os.path.join(OUT, "hopf.json")))["cases"]
    regexes, details = [], []
    for pr, (mileage, vh_p, l1_p, type_p, vn_p) in PAPER.items():
        cyc = json.load(open(os.path.join(OUT, "cycles_%s.json" % pr)))["cases"]
        h = lambda k: field(hopf, "hopf_" + pr, "hopf/0/" + k)
        vh, om, l1 = h("speed")["value"], h("omega")["value"], h("l1")["value"]
        c1, ay, typ = h("c1_real")["value"], h("amplitude_y_mm_per_sqrt_mps")["value"], \
            h("type")["equals"]
        vn = field(cyc, "cycles_" + pr, "nonlinear_critical_speed")["value"]
        at_fold = field(cyc, "cycles_" + pr, "nonlinear_critical_at_fold")["equals"] == "ON"
        vn_text = "%.2f%s" % (vn, "" if at_fold else "*")
        row = "%-10s %7.2f %6.2f %+7.3f%% %7.3f %11.4g %10.4g %-13s %7.4g %6s %-4s |" % (
            mileage, vh, vh_p, 100 * (vh - vh_p) / vh_p, om, l1, c1, typ, ay, vn_text,
            "yes" if vn < vh else "no")
        regexes.append(rx(row))
        details.append(rx("  - %s: V_N = %.3f m/s (" % (mileage, vn)))
    regexes += details   # table2 prints the three rows, then the notes
    json.dump({"description": "rows of examples/table2 formatted from the oracle values of "
               "tests/golden/hopf.json and cycles_P.json (table2's printf formats)",
               "generated_by": "tests/golden/oracle/make_table2_golden.py",
               "stdout_regex_in_order": regexes},
              open(os.path.join(OUT, "table2", "expected.json"), "w"), indent=1)
    print("\n".join(regexes))


if __name__ == "__main__":
    main()
