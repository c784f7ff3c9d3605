#!/usr/bin/env python3
"""still_share.py on the golden run (tests/data/golden/paper-flat-s1, with its
phenotype cache): its row states the episodes, robot-seconds and shares that
the cache's records give, counted here from quadevo.Run.phenotypes(); a file
that is not a phenotypes.bin is refused with status 2.
usage: test_still_share.py SOURCE_DIR"""
import os
import shutil
import subprocess
import sys
import tempfile

import quadevo

root = sys.argv[1]
script = os.path.join(os.path.dirname(os.path.abspath(__file__)), "still_share.py")
golden = os.path.join(root, "tests", "data", "golden", "paper-flat-s1")
failures = []

with tempfile.TemporaryDirectory() as tmp:
    run = os.path.join(tmp, "study", "runs", "r-s1")
    shutil.copytree(golden, run)
    out = os.path.join(tmp, "share.md")
    done = subprocess.run([sys.executable, script, out, run], capture_output=True, text=True)
    if done.returncode != 0:
        failures.append(f"script failed: {done.stderr}")
    else:
        row = [line for line in open(out) if line.startswith("| `")][0]
        cells = [c.strip() for c in row.strip().strip("|").split("|")]
        episodes = quadevo.Run(run).phenotypes()
        seconds = quadevo.Run(run).config["episode.seconds"]
        total = fell = still = 0.0
        n_still = 0
        for i in range(len(episodes["fitness"])):
            s = float(episodes["sim_seconds"][i])
            total += s
            if episodes["fell"][i]:
                fell += s
            elif not episodes["diverged"][i] and abs(episodes["distance"][i]) < 0.05:
                still += s
                n_still += 1
        saved = still * (seconds - 3.0) / seconds
        expect = [str(len(episodes["fitness"])), "%.0f" % total, "%.0f %%" % (100 * fell / total), str(n_still),
                  "%.0f %%" % (100 * still / total), "%.0f %%" % (100 * saved / total)]
        if cells[1:] != expect:
            failures.append(f"row {cells[1:]}, expected {expect}")
        if n_still == 0 or fell == 0:
            failures.append("the golden run should have still and fallen episodes, for the shares to be tested")
    with open(os.path.join(run, "phenotypes.bin"), "wb") as f:
        f.write(b"not a cache")
    bad = subprocess.run([sys.executable, script, out, run], capture_output=True, text=True)
    if bad.returncode != 2 or "phenotypes.bin" not in bad.stderr:
        failures.append(f"bad file: status {bad.returncode}, stderr {bad.stderr!r}")

for f in failures:
    print("FAIL:", f)
sys.exit(1 if failures else 0)
