#!/usr/bin/env python3
"""ground_table.py on a study made of three committed transfer runs:
rough-worst-mj-cur-s1, whose best walks on the 8 other heightfields too;
slope5-worst-mj-cur-s1, whose best stands on every one; and flat-worst-mj-s1,
on flat ground, which the table leaves out. A study with no rough run, and
OUT in a missing folder, are refused with status 2.
usage: test_ground_table.py QUADEVO SOURCE_DIR"""
import csv
import json
import os
import shutil
import subprocess
import sys
import tempfile

quadevo, root = sys.argv[1], sys.argv[2]
script = os.path.join(os.path.dirname(os.path.abspath(__file__)), "ground_table.py")
committed = os.path.join(root, "docs", "results", "transfer")
keep = ["rough-worst-mj-cur-s1", "slope5-worst-mj-cur-s1", "flat-worst-mj-s1"]
failures = []


def make_study(path, runs):
    os.makedirs(os.path.join(path, "runs"))
    with open(os.path.join(committed, "summary.csv"), encoding="utf-8", newline="") as f:
        table = list(csv.reader(f))
    with open(os.path.join(path, "summary.csv"), "w", encoding="utf-8", newline="") as f:
        csv.writer(f, lineterminator="\n").writerows([table[0]] + [r for r in table[1:] if r[1] in runs])
    for run in runs:
        shutil.copytree(os.path.join(committed, "runs", run), os.path.join(path, "runs", run))


with tempfile.TemporaryDirectory() as tmp:
    study = os.path.join(tmp, "study")
    make_study(study, keep)
    out = os.path.join(tmp, "ground.md")
    done = subprocess.run([sys.executable, script, quadevo, study, out], capture_output=True, text=True)
    if done.returncode != 0:
        failures.append("script failed: %s" % done.stderr)
    else:
        text = open(out).read()
        if "| rough-worst-mj-cur | 1 | 1 | 1 | 1 |" not in text:
            failures.append("expected the rough walker to walk on the other heightfields, got:\n" + text)
        if "| slope5-worst-mj-cur | 1 | 0 | 0 | 0 |" not in text:
            failures.append("expected the standing best to walk nowhere, got:\n" + text)
        if "flat-worst-mj" in text:
            failures.append("expected the flat run left out, got:\n" + text)
        # Its own world is the best's recorded nominal trial, and 8 heightfields ran.
        best = json.load(open(os.path.join(study, "runs", "rough-worst-mj-cur-s1", "best.json")))
        own = [t for t in best["meta"]["trials"] if t["world"] == "nominal"][0]["result"]["distance"]
        row = [line for line in text.splitlines() if line.startswith("| rough-worst-mj-cur-s1 |")]
        if not row or not row[0].startswith("| rough-worst-mj-cur-s1 | %.2f |" % own) or not row[0].endswith("| 0 of 8 |"):
            failures.append("expected rough-worst-mj-cur-s1 at %.2f m in its own world, 0 of 8 falls, got %r" % (own, row))
        # The other heightfields are not its own: the mean differs from the own world's distance.
        if row and ("| %.2f / " % own) in row[0]:
            failures.append("expected other heightfields to give another distance, got %r" % row)
    nowhere = os.path.join(tmp, "no", "ground.md")
    bad = subprocess.run([sys.executable, script, quadevo, study, nowhere], capture_output=True, text=True)
    if bad.returncode != 2 or "existing folder" not in bad.stderr or "ground_table.py" not in bad.stderr:
        failures.append("OUT in a missing folder: expected status 2 from ground_table.py, got %d %r"
                        % (bad.returncode, bad.stderr))
    flat = os.path.join(tmp, "flat")
    make_study(flat, ["flat-worst-mj-s1"])
    bad = subprocess.run([sys.executable, script, quadevo, flat, out], capture_output=True, text=True)
    if bad.returncode != 2 or "expected a study with a finished run on rough ground" not in bad.stderr:
        failures.append("a study without a rough run: expected status 2, got %d %r" % (bad.returncode, bad.stderr))

for f in failures:
    print("FAIL:", f)
sys.exit(1 if failures else 0)
