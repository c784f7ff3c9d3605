#!/usr/bin/env python3
"""test_table.py on a tiny course set walked by the binary (the adaptive
controller and one gait alone): each cell states that result's summary, a
result of another set is refused with status 2, and the committed tables
(test.md of docs/results/adapt-tune, adapt-tune-2 and adapt-tune-3) regenerate byte for
byte from their committed results, as do the settings tables
(settings_table.py).
usage: test_test_table.py SOURCE_DIR"""
import glob
import json
import os
import subprocess
import sys
import tempfile

root = sys.argv[1]
binary = os.environ["QUADEVO_BINARY"]
here = os.path.dirname(os.path.abspath(__file__))
script = os.path.join(here, "test_table.py")
library = os.path.join(root, "configs", "library", "library.json")
failures = []


def adapt(*args):
    p = subprocess.run([binary, "adapt", library, *args], capture_output=True, text=True)
    if p.returncode != 0:
        raise SystemExit("quadevo adapt %s: %s" % (" ".join(args), p.stderr))
    return p.stdout


with tempfile.TemporaryDirectory() as tmp:
    sets = {}
    for name, seeds in (("tiny", "[3, 4]"), ("other", "[5, 6]")):
        sets[name] = os.path.join(tmp, name + ".toml")
        with open(sets[name], "w") as f:
            f.write('seconds = 2.0\n[[course]]\nname = "A"\nterrain = "course:flat(0.4m),rough:seed={seed}(1m)"\n'
                    "seeds = %s\n" % seeds)
    files = {}
    for key, args in (("adaptive", ["--courses", sets["tiny"]]), ("flat", ["--courses", sets["tiny"], "--only", "flat"]),
                      ("other", ["--courses", sets["other"]])):
        files[key] = os.path.join(tmp, key + ".json")
        with open(files[key], "w") as f:
            f.write(adapt(*args, "--workers", "2"))
    out = os.path.join(tmp, "table.md")
    done = subprocess.run([sys.executable, script, out, files["adaptive"], files["flat"]], capture_output=True, text=True)
    if done.returncode != 0:
        failures.append("script failed: " + done.stderr)
    else:
        rows = [line for line in open(out) if line.startswith("| ") and not line.startswith("| controller")]
        for row, key in zip(rows, ("adaptive", "flat")):
            summary = json.load(open(files[key]))["summary"]
            cells = [c.strip() for c in row.strip().strip("|").split("|")][1:]
            want = ["%d/%d, %d fell, %.2f ± %.2f" % (s["crossed"], s["episodes"], s["fell"], s["mean_distance"], s["sd_distance"])
                    for s in summary]
            if cells != want:
                failures.append("%s: cells %s, expected %s" % (key, cells, want))
        if "`flat` alone" not in rows[1] or not rows[0].startswith("| adaptive"):
            failures.append("row names: %s" % rows)
    # Two libraries in one table: each row names its own.
    other_library = os.path.join(tmp, "copy.json")
    with open(library) as src, open(other_library, "w") as dst:
        dst.write(src.read())
    files["copy"] = os.path.join(tmp, "copy-walk.json")
    p = subprocess.run([binary, "adapt", other_library, "--courses", sets["tiny"], "--workers", "2"],
                       capture_output=True, text=True)
    with open(files["copy"], "w") as f:
        f.write(p.stdout)
    done = subprocess.run([sys.executable, script, out, files["adaptive"], files["copy"]], capture_output=True, text=True)
    if done.returncode != 0:
        failures.append("two libraries: " + done.stderr)
    else:
        text = open(out).read()
        rows = [line for line in text.splitlines() if line.startswith("| adaptive")]
        if ("the library of each row" not in text or len(rows) != 2 or library not in rows[0]
                or other_library not in rows[1]):
            failures.append("two libraries: rows %s" % rows)
    bad = subprocess.run([sys.executable, script, out, files["adaptive"], files["other"]], capture_output=True, text=True)
    if bad.returncode != 2 or "expected the courses and seeds" not in bad.stderr:
        failures.append("another set: status %d, %r" % (bad.returncode, bad.stderr))

# The committed tables, from their committed results (each table's files are
# in the folder named beside it).
results = os.path.join(root, "docs", "results", "adapt-tune")
tables = [("test.md", "test")]
for search in ("adapt-tune-2", "adapt-tune-3"):
    tables += [(os.path.join("..", search, "test.md"), os.path.join("..", search, "test")),
               (os.path.join("..", search, "why", "table.md"), os.path.join("..", search, "why"))]
tables.append((os.path.join("..", "handover", "tuned-entry", "validation.md"), os.path.join("..", "handover", "tuned-entry")))
tables.append((os.path.join("..", "adapt-tune-3", "transfer-gaits", "screen.md"), os.path.join("..", "adapt-tune-3", "transfer-gaits")))
for table, folder in tables:
    committed = os.path.join(results, table)
    if not os.path.exists(committed):
        continue
    text = open(committed).read()
    first = text.split("\n", 1)[0]
    names = [n.strip("`") for n in first.split(" from ", 1)[1].split(". Set ", 1)[0].split(", ")]
    paths = [os.path.join(results, folder, n) for n in names]
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "table.md")
        p = subprocess.run([sys.executable, script, out, *paths], capture_output=True, text=True, cwd=root)
        if p.returncode != 0:
            failures.append("committed table %s: %s" % (table, p.stderr))
        elif open(out).read() != text:
            failures.append("docs/results/adapt-tune/%s does not regenerate byte for byte from its results" % table)

# The committed settings tables, each from its search's files and the shipped library.
for search in ("adapt-tune", "adapt-tune-2", "adapt-tune-3"):
    settings = os.path.join(root, "docs", "results", search, "settings.md")
    if not os.path.exists(settings):
        continue
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "settings.md")
        p = subprocess.run([sys.executable, os.path.join(here, "settings_table.py"), "docs/results/" + search,
                            "configs/library/library.json", out], capture_output=True, text=True, cwd=root)
        if p.returncode != 0:
            failures.append("settings table of %s: %s" % (search, p.stderr))
        elif open(out).read() != open(settings).read():
            failures.append("docs/results/%s/settings.md does not regenerate byte for byte" % search)
bad = subprocess.run([sys.executable, os.path.join(here, "settings_table.py"), os.path.join(root, "docs"),
                      library, os.path.join(root, "no-such-dir", "x.md")], capture_output=True, text=True)
if bad.returncode != 2 or "tune.json" not in bad.stderr:
    failures.append("settings table on a folder without a search: status %d, %r" % (bad.returncode, bad.stderr))

for f in failures:
    print("FAIL:", f)
sys.exit(1 if failures else 0)
