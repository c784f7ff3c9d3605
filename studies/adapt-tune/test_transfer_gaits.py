#!/usr/bin/env python3
"""transfer_gaits.sh: a missing binary or run stops it with status 2 before
any walk, and every committed library of
docs/results/adapt-tune-3/transfer-gaits is the shipped library with its one
transfer best put in by `quadevo library add --replace`, byte for byte.
(Its screen.md regenerates from its walks in test_test_table.py.)
usage: test_transfer_gaits.py SOURCE_DIR"""
import glob
import os
import shutil
import subprocess
import sys
import tempfile

root = sys.argv[1]
binary = os.environ["QUADEVO_BINARY"]
script = os.path.join(os.path.dirname(os.path.abspath(__file__)), "transfer_gaits.sh")
failures = []

with tempfile.TemporaryDirectory() as tmp:
    out = os.path.join(tmp, "out")
    p = subprocess.run(["bash", script, os.path.join(tmp, "no-binary"), out], capture_output=True, text=True, cwd=root)
    if p.returncode != 2 or "expected the quadevo binary" not in p.stderr:
        failures.append("no binary: status %d, %r" % (p.returncode, p.stderr))
    p = subprocess.run(["bash", script, binary, out, "rough:no-such-run"], capture_output=True, text=True, cwd=root)
    if p.returncode != 2 or "no-such-run/best.json" not in p.stderr or os.path.exists(out):
        failures.append("missing run: status %d, %r, out made: %s" % (p.returncode, p.stderr, os.path.exists(out)))

    libraries = sorted(glob.glob(os.path.join(root, "docs", "results", "adapt-tune-3", "transfer-gaits", "libraries", "*.json")))
    if len(libraries) < 15:
        failures.append("expected the 15 committed libraries, got %d" % len(libraries))
    labels = {"flat": "flat", "rough": "rough", "slope5": "slope:5"}
    for path in libraries:
        name = os.path.basename(path)[:-len(".json")]
        slot, run = name.split("-", 1)
        lib = os.path.join(tmp, name + ".json")
        shutil.copy(os.path.join(root, "configs", "library", "library.json"), lib)
        p = subprocess.run([binary, "library", "add", lib, os.path.join("docs", "results", "transfer", "runs", run),
                            "--label", labels[slot], "--replace"], capture_output=True, text=True, cwd=root)
        if p.returncode != 0:
            failures.append("%s: library add: %s" % (name, p.stderr))
        elif open(lib, "rb").read() != open(path, "rb").read():
            failures.append("%s: not the shipped library with %s as %s" % (path, run, labels[slot]))

for f in failures:
    print("FAIL:", f)
sys.exit(1 if failures else 0)
