#!/usr/bin/env python3
"""Every command's CSV carries the numbers its JSON carries: run the command
with --format json and --format csv and compare the multisets of the finite
numbers (JSON true/false count as 1/0; CSV fields that parse as numbers,
in every section, but for the "unit" column of the parameters).  Numbers are written with 17 significant digits in both,
so they must agree exactly.

usage: json_csv_same.py HUNTING ARG..."""
import collections
import json
import math
import subprocess
import sys

hunting, args = sys.argv[1], sys.argv[2:]


def run(fmt):
    p = subprocess.run([hunting] + args + ["--format", fmt], capture_output=True, text=True)
    if p.returncode not in (0, 1):
        sys.exit("%s: exit status %d\n%s" % (fmt, p.returncode, p.stderr))
    return p.stdout


def json_numbers(v, out):
    if isinstance(v, bool):
        out.append(float(v))
    elif isinstance(v, (int, float)):
        if math.isfinite(v):
            out.append(float(v))
    elif isinstance(v, dict):
        for k in v:
            json_numbers(v[k], out)
    elif isinstance(v, list):
        for x in v:
            json_numbers(x, out)
    return out


def csv_fields(line):
    fields, cur, quoted = [], "", False
    for ch in line:
        if quoted:
            if ch == '"':
                quoted = False
            else:
                cur += ch
        elif ch == '"':
            quoted = True
        elif ch == ",":
            fields.append(cur)
            cur = ""
        else:
            cur += ch
    fields.append(cur)
    return fields


def csv_numbers(text):
    out, sections, header, names = [], [], True, []
    for line in text.split("\n"):
        if line.startswith("# "):
            sections.append(line[2:])
            header = True
            continue
        if line == "":
            continue
        if header:  # the header row of a table
            header = False
            names = csv_fields(line)
            continue
        for name, f in zip(names, csv_fields(line)):
            if name == "unit":  # "1" for a dimensionless parameter is not a value
                continue
            try:
                x = float(f)
            except ValueError:
                continue
            if math.isfinite(x):
                out.append(x)
    return out, sections


j = json_numbers(json.loads(run("json")), [])
c, sections = csv_numbers(run("csv"))
if not sections:
    sys.exit("the CSV has no sections")
cj, cc = collections.Counter(j), collections.Counter(c)
only_json = cj - cc
only_csv = cc - cj
print("%d numbers in JSON, %d in CSV; sections: %s" % (len(j), len(c), ", ".join(sections)))
if only_json or only_csv:
    sys.exit("only in JSON: %s\nonly in CSV: %s" % (sorted(only_json.elements())[:20],
                                                    sorted(only_csv.elements())[:20]))
print("ok: the same numbers")
