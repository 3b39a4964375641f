#!/usr/bin/env python3
"""Run the hunting tool, parse its JSON output and check conditions on it.

usage: json_expect.py STATUS CHECK... -- COMMAND [ARG...]

STATUS is the expected exit status; each CHECK is a Python expression over
the parsed document `d` (and `re`, `math`) that must be true.  The output
must be valid JSON (json.loads); a failed check prints the document."""
import json
import math
import re
import subprocess
import sys

sep = sys.argv.index("--")
status = int(sys.argv[1])
checks = sys.argv[2:sep]
cmd = sys.argv[sep + 1:]
p = subprocess.run(cmd, capture_output=True, text=True)
if p.returncode != status:
    sys.exit("exit status %d, expected %d\n%s" % (p.returncode, status, p.stderr))
try:
    d = json.loads(p.stdout)
except ValueError as e:
    sys.exit("not valid JSON: %s\n%s" % (e, p.stdout[:2000]))
for c in checks:
    try:
        ok = eval(c, {"d": d, "re": re, "math": math})
    except Exception as e:  # a missing key is a failed check
        ok = False
        c = "%s (%s: %s)" % (c, type(e).__name__, e)
    if not ok:
        sys.exit("check failed: %s\n%s" % (c, p.stdout[:3000]))
    print("ok: %s" % c)
