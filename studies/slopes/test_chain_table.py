#!/usr/bin/env python3
"""chain_table.py: on a synthetic summary.csv (the fixture's header, every
column the table does not read 0), a climb, a fall, a creep below the bar and
an unfinished run give the cells and counts the table states, and an unknown
group is refused with status 2, as is a file without the summary's columns
(the package's reader names the file and its header) and a finished run
without a distance; the fixture's chain.md (tests/data/scripts/chain_table) is what
the script writes from the summary.csv beside it (seeds 1-5 of three groups of
docs/results/slopes/summary.csv). (The committed docs table:
test_docs_chain.py.)
usage: test_chain_table.py SOURCE_DIR"""
import csv
import filecmp
import os
import subprocess
import sys
import tempfile

root = sys.argv[1]
script = os.path.join(os.path.dirname(os.path.abspath(__file__)), "chain_table.py")
fixture = os.path.join(root, "tests", "data", "scripts", "chain_table")
failures = []
CHAIN = ["ode-8-oscillation", "ode-long-10-oscillation", "ode-foot-20-long-oscillation"]


def run(*args):
    return subprocess.run([sys.executable, script, *args], capture_output=True, text=True)


with open(os.path.join(fixture, "summary.csv")) as f:
    HEADER = next(csv.reader(f))


def write_summary(path, rows):
    """A summary.csv of ROWS (dicts of the columns the table reads), every other column 0."""
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, HEADER, lineterminator="\n")
        w.writeheader()
        for r in rows:
            w.writerow({**{c: "0" for c in HEADER}, **r})


def row(group, seed, status, distance, fell, seconds="10"):
    return {"group": group, "run": "%s-s%d" % (group, seed), "seed": str(seed), "status": status,
            "distance": distance, "fell": fell, "episode_seconds": seconds}


with tempfile.TemporaryDirectory() as tmp:
    csv_path = os.path.join(tmp, "summary.csv")
    write_summary(csv_path, [row("a-oscillation", 1, "finished", "0.5", "0"),    # 5 cm/s exactly: climbs
                             row("a-oscillation", 2, "finished", "0.49", "0"),   # just below
                             row("b", 1, "finished", "2.0", "1"),                # fell
                             row("b", 2, "running", "", ""),
                             row("c", 1, "finished", "9.0", "0")])               # not asked for
    out = os.path.join(tmp, "chain.md")
    done = run(csv_path, out, "a-oscillation", "b")
    if done.returncode != 0:
        failures.append("script failed: " + done.stderr)
    else:
        rows = {l.split("|")[1].strip(): [c.strip() for c in l.strip().strip("|").split("|")[1:]]
                for l in open(out) if l.startswith("| ") and not l.startswith("| seed")}
        expect = {"1": ["**0.50**", "2.00 fell"], "2": ["0.49", "(running)"], "climbs": ["1 of 2", "0 of 1"]}
        if rows != expect:
            failures.append("rows %r, expected %r" % (rows, expect))
        if "`a`" not in open(out).read():
            failures.append("the -oscillation suffix is not dropped from the column label")
    bad = run(csv_path, out, "nosuch")
    if bad.returncode != 2 or "nosuch" not in bad.stderr:
        failures.append("unknown group: status %d, stderr %r" % (bad.returncode, bad.stderr))

    no_fell = os.path.join(tmp, "no-fell.csv")
    with open(no_fell, "w") as f:
        f.write("group,run,seed,status,distance,episode_seconds\na,a-s1,1,finished,0.5,10\n")
    bad = run(no_fell, out, "a")
    if bad.returncode != 2 or "no-fell.csv: header: expected the columns" not in bad.stderr:
        failures.append("no fell column: status %d, stderr %r" % (bad.returncode, bad.stderr))

    no_distance = os.path.join(tmp, "no-distance.csv")
    write_summary(no_distance, [row("a", 1, "finished", "", "0")])
    bad = run(no_distance, out, "a")
    if bad.returncode != 2 or "no-distance.csv line 2: distance: expected a number" not in bad.stderr:
        failures.append("no distance: status %d, stderr %r" % (bad.returncode, bad.stderr))

    bad = run(os.path.join(tmp, "nosuch.csv"), out, "a")
    if bad.returncode != 2 or "nosuch.csv: expected a study's summary.csv" not in bad.stderr:
        failures.append("no summary: status %d, stderr %r" % (bad.returncode, bad.stderr))

    regenerated = os.path.join(tmp, "fixture-chain.md")
    done = run(os.path.join(fixture, "summary.csv"), regenerated, *CHAIN)
    if done.returncode != 0:
        failures.append("on the fixture's summary: " + done.stderr)
    elif not filecmp.cmp(regenerated, os.path.join(fixture, "chain.md"), shallow=False):
        failures.append("tests/data/scripts/chain_table/chain.md differs from what chain_table.py writes from summary.csv")

for f in failures:
    print("FAIL:", f)
sys.exit(1 if failures else 0)
