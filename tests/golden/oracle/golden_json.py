"""Writing golden files: one format for every oracle script.

A golden file is {"description", "generated_by", "cases": [...]}; a case is
{"name", "command": [hunting arguments], "checks": [...]}; a check is one
field of the command's JSON output:

  {"field": "hopf/0/speed",            path: keys, array indices (-1: last),
                                       or [key=value] to pick the array
                                       element whose key equals value
   "value": 45.37..., "tolerance": {"rel": 1e-10} or {"abs": ...},
   "min": ..., "max": ...,             value -/+ tolerance (CMake cannot
                                       subtract floats; the checker reads these)
   "oracle": "how the value was obtained",
   "command": "hunting ..."}           the command again, for the reader
  {"field": ..., "equals": "supercritical", ...}   a string or JSON literal
  {"field": ..., "length": 1, ...}                  an array's length
"""
import json
import mpmath as mp


def num(x, digits=17):
    return float(mp.nstr(x, digits))


def check_value(cmd, field, value, oracle, rel=None, abs_=None):
    value = mp.mpf(value)
    tol = rel * abs(value) if rel is not None else mp.mpf(abs_)
    return {
        "field": field, "value": num(value),
        "tolerance": {"rel": rel} if rel is not None else {"abs": abs_},
        "min": num(value - tol), "max": num(value + tol),
        "oracle": oracle, "command": "hunting " + " ".join(cmd),
    }


def check_equals(cmd, field, equals, oracle):
    return {"field": field, "equals": equals, "oracle": oracle,
            "command": "hunting " + " ".join(cmd)}


def check_length(cmd, field, length, oracle):
    return {"field": field, "length": length, "oracle": oracle,
            "command": "hunting " + " ".join(cmd)}


def write(path, description, generated_by, cases):
    with open(path, "w") as f:
        json.dump({"description": description, "generated_by": generated_by, "cases": cases},
                  f, indent=1)
        f.write("\n")
