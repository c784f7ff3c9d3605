#!/usr/bin/env python3
"""servo_table.py on a study made of two committed transfer runs and one
unfinished row: flat-worst-mj-s1, whose best walks in its own world and under
all three servo cases, and slope5-scratch-worst-s1, whose best stands; the
unfinished run is left out; a group in two pools counts in both; OUT in a
missing folder, and a study without summary.csv (named), are refused with
status 2.
usage: test_servo_table.py QUADEVO SOURCE_DIR"""
import csv
import json
import os
import shutil
import subprocess
import sys
import tempfile

quadevo, root = sys.argv[1], sys.argv[2]
script = os.path.join(os.path.dirname(os.path.abspath(__file__)), "servo_table.py")
committed = os.path.join(root, "docs", "results", "transfer")
keep = {"flat-worst-mj-s1", "slope5-scratch-worst-s1"}
failures = []

with tempfile.TemporaryDirectory() as tmp:
    study = os.path.join(tmp, "study")
    os.makedirs(os.path.join(study, "runs"))
    with open(os.path.join(committed, "summary.csv"), encoding="utf-8", newline="") as f:
        table = list(csv.reader(f))
    rows = [r for r in table[1:] if r[1] in keep]
    # An unfinished run of the same group: its row, renamed, with no run directory.
    unfinished = list(rows[0] if rows[0][1] == "flat-worst-mj-s1" else rows[1])
    unfinished[1], unfinished[3] = "flat-worst-mj-s2", "unfinished"
    with open(os.path.join(study, "summary.csv"), "w", encoding="utf-8", newline="") as f:
        csv.writer(f, lineterminator="\n").writerows([table[0]] + rows + [unfinished])
    for run in ("flat-worst-mj-s1", "slope5-scratch-worst-s1"):
        shutil.copytree(os.path.join(committed, "runs", run), os.path.join(study, "runs", run))
    out = os.path.join(tmp, "servo.md")
    done = subprocess.run([sys.executable, script, quadevo, study, out], capture_output=True, text=True)
    if done.returncode != 0:
        failures.append("script failed: %s" % done.stderr)
    else:
        text = open(out).read()
        if "| flat-worst-mj | 1 | 1 | 1 | 1 | 1 | 1 |" not in text:
            failures.append("expected the flat best to walk in all four cases, got:\n" + text)
        if "| slope5-scratch-worst | 1 | 0 | 0 | 0 | 0 | 0 |" not in text:
            failures.append("expected the standing best to walk in none, got:\n" + text)
        if "flat-worst-mj-s2" in text:
            failures.append("expected the unfinished run left out, got:\n" + text)
        # Its own world is the best's recorded nominal trial.
        best = json.load(open(os.path.join(study, "runs", "flat-worst-mj-s1", "best.json")))
        own = [t for t in best["meta"]["trials"] if t["world"] == "nominal"][0]["result"]["distance"]
        if "| flat-worst-mj-s1 | %.2f |" % own not in text:
            failures.append("expected flat-worst-mj-s1's own-world distance %.2f, got:\n%s" % (own, text))
        if "| worst-mj | 1 | 1 | 1 | 1 | 1 | 1 |" not in text:
            failures.append("expected the worst-mj pool's row, got:\n" + text)
        # flat-worst-mj is in two pools (summary.csv: "worst-mj;worst-mj-cur"): it counts in each.
        if "| worst-mj-cur | 1 | 1 | 1 | 1 | 1 | 1 |" not in text:
            failures.append("expected flat-worst-mj counted in its second pool too, got:\n" + text)
    nowhere = os.path.join(tmp, "no", "servo.md")
    bad = subprocess.run([sys.executable, script, quadevo, study, nowhere], capture_output=True, text=True)
    if bad.returncode != 2 or "existing folder" not in bad.stderr:
        failures.append("OUT in a missing folder: expected status 2, got %d %r" % (bad.returncode, bad.stderr))
    os.remove(os.path.join(study, "summary.csv"))
    bad = subprocess.run([sys.executable, script, quadevo, study, out], capture_output=True, text=True)
    if bad.returncode != 2 or "summary.csv" not in bad.stderr:
        failures.append("a study without summary.csv: expected status 2 naming it, got %d %r" % (bad.returncode, bad.stderr))

for f in failures:
    print("FAIL:", f)
sys.exit(1 if failures else 0)
