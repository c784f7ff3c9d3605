#!/usr/bin/env python3
"""scripts/where_runs_end.py: on a synthetic raw.jsonl, a crossing, falls over
two segments and a stop give the counts the table states, single entries and
other courses are left out, a bad file is refused with status 2; the committed
where.md tables (held-out seeds 61-100 and 141-180) are what the script
writes from the committed files.
usage: test_where_runs_end.py SOURCE_DIR"""
import filecmp
import json
import os
import subprocess
import sys
import tempfile

root = sys.argv[1]
script = os.path.join(root, "scripts", "where_runs_end.py")
failures = []
HELDOUT = "docs/results/adapt/handover-reflex-s1/heldout-61-100"
COMMITTED = ["without the reflex=" + HELDOUT + "-without/raw.jsonl",
             "pitch reflex 10°, crouch 0.2 rad=" + HELDOUT + "/raw.jsonl",
             "and the 20° entry evolved with them=docs/results/adapt/handover-reflex-loop-s1/heldout-61-100/raw.jsonl",
             "and the crest's hold ends after 8 s=docs/results/adapt/handover-reflex-loop-crest-hold-s1/heldout-61-100/raw.jsonl"]
# The seeds 141-180, held out from every choice above (where.md beside the crest hold's runs).
FRESH = "docs/results/adapt/handover-reflex-loop-crest-hold-s1/heldout-141-180"
COMMITTED_FRESH = ["the 20° entry evolved with the pitch reflex=docs/results/adapt/handover-reflex-loop-s1/heldout-141-180/raw.jsonl",
                   "and the crest's hold ends after 8 s=" + FRESH + "/raw.jsonl"]


def run(*args):
    return subprocess.run([sys.executable, script, *args], capture_output=True, text=True, cwd=root)


def record(course, controller, fell, segment, crossed):
    return json.dumps({"course": course, "seed": 1, "controller": controller,
                       "result": {"fell": fell, "final_segment": segment, "crossed": crossed, "distance": 1.0}})


with tempfile.TemporaryDirectory() as tmp:
    raw = os.path.join(tmp, "raw.jsonl")
    with open(raw, "w") as f:
        f.write("\n".join([record("D (rough, slope 20)", "adaptive", False, 3, True),
                           record("D (rough, slope 20)", "adaptive", True, 1, False),
                           record("D (rough, slope 20)", "adaptive", True, 1, False),
                           record("D (rough, slope 20)", "adaptive", True, 3, False),
                           record("D (rough, slope 20)", "adaptive", False, 2, False),
                           record("D (rough, slope 20)", "flat", True, 0, False),
                           record("C (rough, slope 14)", "adaptive", True, 0, False)]) + "\n")
    out = os.path.join(tmp, "where.md")
    done = run(out, "D", "lib=" + raw)
    if done.returncode != 0:
        failures.append("script failed: " + done.stderr)
    else:
        row = [l for l in open(out) if l.startswith("| lib |")]
        want = "| lib | 5 | 1 | 0 | 2 | 0 | 1 | 0 | 0 | 1 | 0 |\n"
        if row != [want]:
            failures.append("row %r, expected %r" % (row, want))
    bad = run(out, "B", "lib=" + raw)
    if bad.returncode != 2 or "expected adaptive runs on course B" not in bad.stderr:
        failures.append("no runs: status %d, stderr %r" % (bad.returncode, bad.stderr))
    with open(raw, "a") as f:
        f.write("{\"course\": 3}\n")
    bad = run(out, "D", "lib=" + raw)
    if bad.returncode != 2 or "raw.jsonl:8" not in bad.stderr:
        failures.append("a bad record: status %d, stderr %r" % (bad.returncode, bad.stderr))

    regenerated = os.path.join(tmp, "committed.md")
    for folder, files in ((HELDOUT, COMMITTED), (FRESH, COMMITTED_FRESH)):
        done = run(regenerated, "D", *files)
        committed = os.path.join(root, folder, "where.md")
        if done.returncode != 0:
            failures.append("on the committed files: " + done.stderr)
        elif not filecmp.cmp(regenerated, committed, shallow=False):
            failures.append(folder + "/where.md differs from what where_runs_end.py writes")

for f in failures:
    print("FAIL:", f)
sys.exit(1 if failures else 0)
