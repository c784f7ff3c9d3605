#!/usr/bin/env python3
"""Do a study's rough-ground bests walk on rough ground they were not scored on?
usage: ground_table.py QUADEVO STUDY_DIR OUT.md
Replays the best of every finished run of STUDY_DIR whose ground is rough
(summary.csv's order) in its own world and in the robustness battery's
other_ground case: the same roughness on 8 heightfields that no evolution or
course set uses (terrain seeds 70001-70008, one an episode; `quadevo
robustness --cases other_ground --seeds 8`, docs/deploy.md#robustness). A
best walks there when it falls on none of the 8 and goes at least 0.2 m/s
on their mean, the rule of servo_table.py beside it. Tables per group, per
pool and per run. Writes OUT.md aside, then renames it."""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import servo_table  # noqa: E402

HEIGHTFIELDS = 8
CASES = [("other_ground", "%d other heightfields" % HEIGHTFIELDS)]


def table(study, rows):
    out = ["Written by `studies/transfer/ground_table.py` from the finished rough-ground runs of `%s`; do not edit." % study,
           "",
           "Each best in its own world and on the same roughness on %d heightfields no run was scored on (the "
           "`other_ground` case of `quadevo robustness`, terrain seeds 70001-%d; docs/deploy.md#robustness): "
           "distance in m, the mean / the least of the %d; \"no walk\" under %.1f m/s on the mean, \"fell\" a fall "
           "on any." % (HEIGHTFIELDS, 70000 + HEIGHTFIELDS, HEIGHTFIELDS, servo_table.WALK_SPEED),
           ""]
    out += servo_table.group_and_pool_tables(rows, CASES, "walk there too",
                                             pool_note="A protocol's rough and 5° groups together")
    out += ["",
            "## Per run",
            "",
            "| run | own world | other heightfields, mean / least | falls |",
            "| --- | ---: | ---: | ---: |"]
    for r in rows:
        own, other = r["cases"]["nominal"], r["cases"]["other_ground"]
        out.append("| %s | %s | %s / %.2f | %d of %d |" % (
            r["run"], servo_table.cell(own, r["seconds"]), servo_table.cell(other, r["seconds"]), other["distance_min"],
            other["falls"] + other["diverged"], other["episodes"]))
    return "\n".join(out) + "\n"


if __name__ == "__main__":
    servo_table.write_table(sys.argv, "ground_table.py QUADEVO STUDY_DIR OUT.md", table, CASES, ["--seeds", str(HEIGHTFIELDS)],
                            keep=lambda r: "rough" in r["terrain"], what="a finished run on rough ground")
