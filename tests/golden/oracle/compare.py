#!/usr/bin/python3
"""Offline report: the relative difference of every numeric golden field from
the tool's output (what the ctest checks pass/fail on, in figures).
    /usr/bin/python3 compare.py BUILD/tools/hunting ../*.json
"""
import json
import subprocess
import sys


def resolve(doc, path):
    for part in path.split("/"):
        if part.startswith("[") and part.endswith("]"):
            conds = [c.split("=", 1) for c in part[1:-1].split(",")]
            doc = next(e for e in doc
                       if all(k in e and e[k] is not None and float(e[k]) == float(v)
                              for k, v in conds))
        elif isinstance(doc, list):
            doc = doc[int(part)]
        else:
            doc = doc[part]
    return doc


def main():
    exe = sys.argv[1]
    worst = 0.0
    for path in sys.argv[2:]:
        g = json.load(open(path))
        for case in g["cases"]:
            out = json.loads(subprocess.run([exe] + case["command"], capture_output=True,
                                            text=True, check=True).stdout)
            for c in case["checks"]:
                if "value" not in c:
                    continue
                try:
                    got = resolve(out, c["field"])
                except (KeyError, IndexError, StopIteration):
                    print("%-34s %-40s MISSING" % (case["name"], c["field"]))
                    continue
                v = c["value"]
                rel = abs(got - v) / abs(v) if v else abs(got - v)
                tol = c["tolerance"]
                ok = c["min"] <= got <= c["max"]
                print("%-34s %-44s golden %-22.17g got %-22.17g rel %.1e tol %s %s"
                      % (case["name"], c["field"], v, got, rel, tol, "ok" if ok else "FAIL"))
                worst = max(worst, rel)
    print("largest relative difference: %.2e" % worst)


if __name__ == "__main__":
    main()
