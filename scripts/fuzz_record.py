#!/usr/bin/env python3
"""Record fuzz runs and write their table (docs/reliability.md#fuzzing).

  scripts/fuzz_record.py add TARGET SECONDS STATUS [COMMIT]   after scripts/fuzz.sh ran TARGET:
      appends build-fuzz/TARGET.log's final statistics to docs/results/fuzz/runs.tsv
      (COMMIT: the commit the target was built from; default HEAD)
  scripts/fuzz_record.py table                     writes docs/results/fuzz/table.md from runs.tsv

STATUS is "none" or "found". Every number in the table comes from runs.tsv,
which holds libFuzzer's own final statistics of each run.
"""
import datetime
import os
import re
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
RUNS = os.path.join(ROOT, "docs", "results", "fuzz", "runs.tsv")
TABLE = os.path.join(ROOT, "docs", "results", "fuzz", "table.md")
COLUMNS = ["date", "commit", "target", "seconds", "executions", "cov", "corpus_units", "peak_rss_mb", "findings"]


def fail(message):
    sys.stderr.write("fuzz_record.py: " + message + "\n")
    sys.exit(2)


def write_aside(path, text):
    tmp = path + ".tmp." + str(os.getpid())
    with open(tmp, "w") as f:
        f.write(text)
    os.replace(tmp, path)


def add(target, seconds, status, commit=None):
    log = os.path.join(ROOT, "build-fuzz", target + ".log")
    try:
        text = open(log, errors="replace").read()
    except OSError as e:
        fail(f"{log}: expected libFuzzer's log of the run, got {e.strerror}")
    executions = re.search(r"stat::number_of_executed_units:\s*(\d+)", text)
    rss = re.search(r"stat::peak_rss_mb:\s*(\d+)", text)
    cov = re.findall(r"cov: (\d+) ft: \d+ corp: (\d+)/", text)
    if not executions or not cov:
        fail(f"{log}: expected libFuzzer's final statistics (stat::number_of_executed_units, cov:), got none")
    if not commit:
        commit = subprocess.run(["git", "-C", ROOT, "rev-parse", "--short", "HEAD"], capture_output=True,
                                text=True).stdout.strip()
    row = [datetime.date.today().isoformat(), commit or "?", target, seconds, executions.group(1), cov[-1][0], cov[-1][1],
           rss.group(1) if rss else "", status]
    lines = open(RUNS).read().splitlines() if os.path.exists(RUNS) else ["\t".join(COLUMNS)]
    if lines[0].split("\t") != COLUMNS:
        fail(f"{RUNS}: header: expected {' '.join(COLUMNS)}, got {lines[0]}")
    write_aside(RUNS, "\n".join(lines + ["\t".join(row)]) + "\n")


def table():
    if not os.path.exists(RUNS):
        fail(f"{RUNS}: expected the recorded runs, got no file")
    lines = open(RUNS).read().splitlines()
    rows = [dict(zip(COLUMNS, l.split("\t"))) for l in lines[1:] if l]
    md = ["Made by `scripts/fuzz_record.py table` from runs.tsv (libFuzzer's final statistics of each run); do not edit.", "",
          "| date | commit | target | seconds | executions | cov (edges) | corpus | peak RSS (MB) | findings |",
          "| --- | --- | --- | --- | --- | --- | --- | --- | --- |"]
    for r in rows:
        md.append("| " + " | ".join([r["date"], r["commit"], r["target"], r["seconds"], f"{int(r['executions']):,}",
                                     r["cov"], r["corpus_units"], r["peak_rss_mb"], r["findings"]]) + " |")
    write_aside(TABLE, "\n".join(md) + "\n")


if __name__ == "__main__":
    if len(sys.argv) in (5, 6) and sys.argv[1] == "add":
        if sys.argv[4] not in ("none", "found"):
            fail(f"STATUS: expected none or found, got {sys.argv[4]}")
        add(sys.argv[2], sys.argv[3], sys.argv[4], sys.argv[5] if len(sys.argv) == 6 else None)
    elif len(sys.argv) == 2 and sys.argv[1] == "table":
        table()
    else:
        fail("usage: fuzz_record.py add TARGET SECONDS none|found [COMMIT]  |  fuzz_record.py table")
