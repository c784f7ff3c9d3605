#!/usr/bin/env python3
"""Do a study's bests walk on a servo closer to a real one?
usage: servo_table.py QUADEVO STUDY_DIR OUT.md
Replays the best of every finished run of STUDY_DIR (summary.csv's order) in
its own world and under the robustness battery's three DC-motor servo cases,
which no run of the study evolved with: the torque-speed curve and 10 Hz and
5 Hz lags of the commanded angle (`quadevo robustness --cases`,
docs/deploy.md#robustness). A best walks where it goes at least 0.2 m/s
(distance over the config's episode.seconds) without a fall, the rule of
the study's Transfer tables. Tables every run, then per group how many walk
in each case. Writes OUT.md aside, then renames it."""
import json
import os
import subprocess
import sys
from pathlib import Path

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
import results_io  # noqa: E402

CASES = [("servo_curve", "torque-speed curve"), ("servo_lag_10hz", "10 Hz lag"), ("servo_lag_5hz", "5 Hz lag")]
WALK_SPEED = 0.2  # m/s


def fail(message):
    sys.stderr.write("%s: %s\n" % (os.path.basename(sys.argv[0]), message))
    sys.exit(2)


def replay(quadevo, run, case_list=CASES, extra=()):
    """The best of RUN under CASE_LIST (and the nominal case) of `quadevo robustness`, with EXTRA arguments."""
    try:
        run.require("best.json", "config.toml")
        seconds = float(run.config()["episode.seconds"])
    except results_io.ResultsError as e:
        fail(str(e))
    names = ",".join(name for name, _ in case_list)
    p = subprocess.run([quadevo, "robustness", str(run.path / "best.json"), "--config", str(run.path / "config.toml"),
                        "--cases", names] + list(extra), capture_output=True, text=True)
    if p.returncode != 0:
        fail("%s: quadevo robustness failed (status %d): %s" % (run.path, p.returncode, p.stderr.strip()[:300]))
    cases = {c["name"]: c for c in json.loads(p.stdout)["cases"]}
    missing = [name for name, _ in case_list if name not in cases]
    if missing:  # a robot file that models the servo already: the study's runs all use the ideal one
        fail("%s: expected the battery's cases %s, got none (does its robot model the servo?)" % (run.path, missing))
    return seconds, cases


def walks(case, seconds):
    return case["falls"] == 0 and case["diverged"] == 0 and case["distance_mean"] >= WALK_SPEED * seconds


def cell(case, seconds):
    text = "%.2f" % case["distance_mean"]
    if case["falls"] or case["diverged"]:
        return text + ", fell"
    return text + ("" if walks(case, seconds) else ", no walk")


def counts_table(rows, key, case_list=CASES):
    """A row per value of KEY, in order: how many of its runs walk in each case."""
    values = []
    for r in rows:
        if r[key] not in values:
            values.append(r[key])
    out = []
    for v in values:
        mine = [r for r in rows if r[key] == v]
        counts = [sum(walks(r["cases"][name], r["seconds"]) for r in mine) for name in ["nominal"] + [n for n, _ in case_list]]
        every = sum(all(walks(r["cases"][name], r["seconds"]) for name, _ in case_list) for r in mine)
        out.append("| %s | %d | %s | %d |" % (v, len(mine), " | ".join(str(c) for c in counts), every))
    return out


def group_and_pool_tables(rows, case_list, every_column, pool_note="A protocol's flat, rough and 5° groups together"):
    """The Per group and Per pool sections: how many finished runs walk in each case."""
    out = ["## Per group",
           "",
           "| group | finished runs | walk in their own world | " + " | ".join("walk, %s" % what for _, what in case_list)
           + " | %s |" % every_column,
           "| --- | ---: | ---: | " + " | ".join("---:" for _ in case_list) + " | ---: |"]
    out += counts_table(rows, "group", case_list)
    pool_order = []  # in the order of their first run
    for r in rows:
        for p in r["pool"].split(";"):
            if p and p not in pool_order:
                pool_order.append(p)
    if pool_order:
        out += ["",
                "## Per pool",
                "",
                "%s (summary.md's Transfer by pool)." % pool_note,
                "",
                "| pool | finished runs | walk in their own world | "
                + " | ".join("walk, %s" % what for _, what in case_list) + " | %s |" % every_column,
                "| --- | ---: | ---: | " + " | ".join("---:" for _ in case_list) + " | ---: |"]
        # A group may be in several pools (summary.csv joins them with ';'): it counts in each.
        by_pool = [dict(r, pool=p) for r in rows for p in r["pool"].split(";") if p]
        out += counts_table(sorted(by_pool, key=lambda r: pool_order.index(r["pool"])), "pool", case_list)
    return out


def table(study, rows):
    out = ["Written by `studies/transfer/servo_table.py` from the finished runs of `%s`; do not edit." % study,
           "",
           "Each best in its own world and under the three DC-motor servo cases of `quadevo robustness`, which "
           "no run evolved with (docs/deploy.md#robustness): distance in m; \"no walk\" under %.1f m/s, "
           "\"fell\" a fall." % WALK_SPEED,
           ""]
    out += group_and_pool_tables(rows, CASES, "walk under all three")
    out += ["",
            "## Per run",
            "",
            "| run | own world | " + " | ".join(what for _, what in CASES) + " | stride (Hz), own / 5 Hz lag |",
            "| --- | ---: | " + " | ".join("---:" for _ in CASES) + " | ---: |"]
    for r in rows:
        c = r["cases"]
        out.append("| %s | %s | %s | %.2f / %.2f |" % (
            r["run"], cell(c["nominal"], r["seconds"]), " | ".join(cell(c[name], r["seconds"]) for name, _ in CASES),
            c["nominal"]["gait"]["stride_hz"], c["servo_lag_5hz"]["gait"]["stride_hz"]))
    return "\n".join(out) + "\n"


def finished_runs(study_dir, keep=lambda row: True, what="a finished run"):
    """The study of STUDY_DIR and its finished rows of summary.csv that KEEP keeps (at least one: WHAT)."""
    study = results_io.Study(study_dir)
    try:
        finished = [r for r in study.summary() if r["status"] == "finished" and keep(r)]
    except results_io.ResultsError as e:
        fail(str(e))
    if not finished:
        fail("%s: expected a study with %s, got none" % (study_dir / "summary.csv", what))
    return study, finished


def write_table(argv, usage, table_fn, case_list=CASES, extra=(), keep=lambda row: True, what="a finished run"):
    """The command line of a case table: QUADEVO STUDY_DIR OUT.md; replays the finished runs that KEEP keeps
    under CASE_LIST and writes TABLE_FN(study name, rows) to OUT.md, aside first."""
    if len(argv) != 4:
        fail("usage: " + usage)
    quadevo, study_dir, out = argv[1], Path(argv[2]), Path(argv[3])
    if not out.parent.is_dir():
        fail("%s: expected OUT.md in an existing folder, got no folder %s" % (out, out.parent))
    study, finished = finished_runs(study_dir, keep, what)
    rows = []
    for r in finished:
        seconds, cases = replay(quadevo, study.run(r["run"]), case_list, extra)
        rows.append({"group": r["group"], "pool": r.get("pool", ""), "run": r["run"], "seconds": seconds, "cases": cases})
    text = table_fn(study_dir.name, rows)
    results_io.write_atomic(out, text)
    sys.stdout.write(text)


if __name__ == "__main__":
    write_table(sys.argv, "servo_table.py QUADEVO STUDY_DIR OUT.md", table)
