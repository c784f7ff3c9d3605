#!/usr/bin/env python3
"""A committed table of docs/results/transfer is what its script (beside this
file) writes from the committed runs: a docs test, as the table's own check
(the script's: test_servo_table.py, test_ground_table.py).
usage: test_docs_table.py QUADEVO SOURCE_DIR SCRIPT TABLE
e.g.   test_docs_table.py build/quadevo . servo_table.py servo.md"""
import filecmp
import os
import subprocess
import sys
import tempfile

quadevo, root, name, table = sys.argv[1:5]
script = os.path.join(os.path.dirname(os.path.abspath(__file__)), name)
committed = os.path.join(root, "docs", "results", "transfer")
failures = []

with tempfile.TemporaryDirectory() as tmp:
    regenerated = os.path.join(tmp, table)
    done = subprocess.run([sys.executable, script, quadevo, committed, regenerated], capture_output=True, text=True)
    if done.returncode != 0:
        failures.append("on the committed study: " + done.stderr)
    elif not os.path.exists(os.path.join(committed, table)):
        failures.append("docs/results/transfer/%s is missing" % table)
    elif not filecmp.cmp(regenerated, os.path.join(committed, table), shallow=False):
        failures.append("docs/results/transfer/%s differs from what %s writes: run "
                        "`studies/transfer/%s build/quadevo docs/results/transfer docs/results/transfer/%s`"
                        % (table, name, name, table))

for f in failures:
    print("FAIL:", f)
sys.exit(1 if failures else 0)
