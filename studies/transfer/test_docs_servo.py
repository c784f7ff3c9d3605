#!/usr/bin/env python3
"""The committed docs/results/transfer/servo.md is what servo_table.py (beside
this file) writes from the committed runs: a docs test, as the table's own
check (the script's: test_servo_table.py).
usage: test_docs_servo.py QUADEVO SOURCE_DIR"""
import filecmp
import os
import subprocess
import sys
import tempfile

quadevo, root = sys.argv[1], sys.argv[2]
script = os.path.join(os.path.dirname(os.path.abspath(__file__)), "servo_table.py")
committed = os.path.join(root, "docs", "results", "transfer")
failures = []

with tempfile.TemporaryDirectory() as tmp:
    regenerated = os.path.join(tmp, "servo.md")
    done = subprocess.run([sys.executable, script, quadevo, committed, regenerated], capture_output=True, text=True)
    if done.returncode != 0:
        failures.append("on the committed study: " + done.stderr)
    elif not os.path.exists(os.path.join(committed, "servo.md")):
        failures.append("docs/results/transfer/servo.md is missing")
    elif not filecmp.cmp(regenerated, os.path.join(committed, "servo.md"), shallow=False):
        failures.append("docs/results/transfer/servo.md differs from what servo_table.py writes: run "
                        "`studies/transfer/servo_table.py build/quadevo docs/results/transfer docs/results/transfer/servo.md`")

for f in failures:
    print("FAIL:", f)
sys.exit(1 if failures else 0)
