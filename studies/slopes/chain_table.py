#!/usr/bin/env python3
"""A curriculum chain of a study, seed by seed: one row per seed, one column per
group (a step of the chain), each cell the distance up the slope (m) that the
run's best covered in its own world and engine, from the study's summary.csv
(read by the quadevo package, studies/results_io.py).
A cell is bold when the best climbs: at least MIN_SPEED m/s up without a fall
(the bar of the slopes issue and of the study's findings table).
usage: chain_table.py SUMMARY_CSV OUT.md GROUP ..."""
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
import results_io  # noqa: E402

MIN_SPEED = 0.05  # m/s up the slope, without a fall


def fail(message):
    sys.stderr.write("chain_table.py: %s\n" % message)
    sys.exit(2)


def number(row, key, where):
    value = row.get(key)
    if value is None or math.isnan(value):
        fail("%s: %s: expected a number, got none" % (where, key))
    return value


if len(sys.argv) < 4:
    fail("usage: chain_table.py SUMMARY_CSV OUT.md GROUP ...")
summary, out, groups = sys.argv[1], sys.argv[2], sys.argv[3:]
try:
    rows = results_io.read_summary(summary)
except results_io.ResultsError as e:
    fail("%s (expected a study's summary.csv)" % e)

cells = {}  # (group, seed) -> text
climbed = {g: 0 for g in groups}
finished = {g: 0 for g in groups}
seeds = set()
for i, row in enumerate(rows):
    g = row["group"]
    if g not in climbed:
        continue
    where = "%s line %d" % (summary, i + 2)
    seed = row["seed"]
    seeds.add(seed)
    if row["status"] != "finished":
        cells[(g, seed)] = "(%s)" % row["status"]
        continue
    finished[g] += 1
    distance = number(row, "distance", where)
    fell = row["fell"]
    text = "%.2f" % distance + (" fell" if fell else "")
    if not fell and distance >= MIN_SPEED * number(row, "episode_seconds", where):
        climbed[g] += 1
        text = "**%s**" % text
    cells[(g, seed)] = text
for g in groups:
    if not any(k[0] == g for k in cells):
        fail("%s: no run of group %r" % (summary, g))


def label(group):
    return group[:-len("-oscillation")] if group.endswith("-oscillation") else group


lines = ["# The chain seed by seed",
         "",
         "Written by `studies/slopes/chain_table.py` from %s. Each cell: the distance (m) the run's best covered up the "
         "slope in its own world, engine and episode; **bold**: it climbs (≥ %.0f cm/s without a fall)." %
         (os.path.basename(summary), MIN_SPEED * 100),
         "",
         "| seed | " + " | ".join("`%s`" % label(g) for g in groups) + " |",
         "|---:|" + "---:|" * len(groups)]
for s in sorted(seeds):
    lines.append("| %d | " % s + " | ".join(cells.get((g, s), "") for g in groups) + " |")
lines.append("| climbs | " + " | ".join("%d of %d" % (climbed[g], finished[g]) for g in groups) + " |")
results_io.write_atomic(out, "\n".join(lines) + "\n")
