#!/usr/bin/env python3
"""Model files: `hunting model --dump` then `--model` gives the same model to
the last bit (the Hopf speed, l1 and omega are bit-identical to the run with
the original options), a second dump of the loaded file is identical, and
--set on the command line overrides the file.

usage: model_roundtrip.py HUNTING WORKDIR"""
import json
import os
import subprocess
import sys

hunting, work = sys.argv[1:3]
os.makedirs(work, exist_ok=True)


def run(*args):
    return subprocess.run([hunting] + list(args), check=True, capture_output=True,
                          text=True).stdout


opts = ["--preset", "lma-50k", "--set", "K1x=1234567.891", "--set", "m=1500.1",
        "--set", "lam_scale=1.1", "--flange", "deadband"]
dump = run("model", "--dump", *opts)
path = os.path.join(work, "model.json")
with open(path, "w") as f:
    f.write(dump)
doc = json.loads(dump)
assert doc["parameters"]["K1x_N_per_m"] == 1234567.891
assert doc["parameters"]["m_kg"] == 1500.1
assert doc["conicity"] == {"preset": "lma-50k"}
assert doc["flange"] == "deadband"

direct = json.loads(run("hopf", *opts, "--format", "json"))["hopf"]
loaded = json.loads(run("hopf", "--model", path, "--format", "json"))["hopf"]
assert len(direct) >= 1 and len(direct) == len(loaded)
for a, b in zip(direct, loaded):
    for key in ("speed", "omega", "l1"):
        assert a[key] == b[key], (key, a[key], b[key])   # to the last bit
print("V_H = %r from the options and from the model file" % direct[0]["speed"])
assert run("model", "--dump", "--model", path) == dump, "second dump differs"

# the command line overrides the file
over = json.loads(run("model", "--dump", "--model", path, "--set", "m=1700",
                      "--preset", "lma-100k"))
assert over["parameters"]["m_kg"] == 1700.0
assert over["parameters"]["K1x_N_per_m"] == 1234567.891
assert over["conicity"] == {"preset": "lma-100k"}
print("ok")
