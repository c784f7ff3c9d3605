#!/usr/bin/env python3
"""The same gaits under both MuJoCo servo formulations (episode.mujoco_servo).
usage: servo_compare.py QUADEVO OUT.md RUN_DIR ...
Replays each MuJoCo run's best.json in its own world (config.toml, whose servo
is "rotor": every run so far) and again with episode.mujoco_servo = "joint",
the formulation without rotors (docs/robot.md#mujoco): the run's config read
and changed as a quadevo.Config (studies/results_io.py) and saved aside. It
tables distance, fall and fitness side by side. Runs in another engine are
skipped and counted. Writes OUT.md aside, then renames it."""
import json
import os
import subprocess
import sys
import tempfile
from pathlib import Path

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
import results_io  # noqa: E402


def fail(message):
    sys.stderr.write("servo_compare.py: %s\n" % message)
    sys.exit(2)


def simulate(quadevo, genome, config):
    p = subprocess.run([quadevo, "simulate", str(genome), "--config", str(config)], capture_output=True, text=True)
    if p.returncode != 0:
        fail("%s: quadevo simulate failed (status %d): %s" % (config, p.returncode, p.stderr.strip()[:300]))
    return json.loads(p.stdout)


def measure(quadevo, path, tmp):
    run = results_io.Run(path)
    try:
        run.require("best.json", "config.toml")
        config = run.config().copy()
    except results_io.ResultsError as e:
        fail(str(e))
    if config["episode.engine"] != "mujoco":
        return None
    rotor = simulate(quadevo, run.path / "best.json", run.path / "config.toml")
    joint_config = Path(tmp) / "joint.toml"
    config["episode.mujoco_servo"] = "joint"
    config.save(joint_config)
    joint = simulate(quadevo, run.path / "best.json", joint_config)
    return {"run": str(run), "rotor": rotor, "joint": joint}


def fell(r):
    return r["fell"] or r["diverged"]


def table(rows, skipped):
    agree = sum(1 for r in rows if fell(r["rotor"]) == fell(r["joint"]))
    walkers = [r for r in rows if not fell(r["rotor"]) and not fell(r["joint"])]
    deltas = sorted(abs(r["joint"]["distance"] - r["rotor"]["distance"]) for r in walkers)
    median = deltas[len(deltas) // 2] if deltas else float("nan")
    out = ["Written by `studies/levers/servo_compare.py`; do not edit.",
           "",
           "%d MuJoCo best gaits (%d runs in another engine skipped): the fall agrees in %d; of the %d that fall in "
           "neither, the median |distance difference| is %.3f m." % (len(rows), skipped, agree, len(walkers), median),
           "",
           "| run | distance rotor (m) | distance joint (m) | fell rotor | fell joint | fitness rotor | fitness joint |",
           "| --- | ---: | ---: | --- | --- | ---: | ---: |"]
    for r in rows:
        a, b = r["rotor"], r["joint"]
        out.append("| `%s` | %.3f | %.3f | %s | %s | %.3f | %.3f |" % (
            r["run"], a["distance"], b["distance"], "yes" if fell(a) else "no", "yes" if fell(b) else "no",
            a["fitness"], b["fitness"]))
    return "\n".join(out) + "\n"


def main(argv):
    if len(argv) < 4:
        fail("usage: servo_compare.py QUADEVO OUT.md RUN_DIR ...")
    quadevo, out = argv[1], Path(argv[2])
    if not out.parent.is_dir():
        fail("%s: expected OUT.md in an existing folder, got no folder %s" % (out, out.parent))
    rows, skipped = [], 0
    with tempfile.TemporaryDirectory() as tmp:
        for run in argv[3:]:
            row = measure(quadevo, Path(run), tmp)
            if row is None:
                skipped += 1
            else:
                rows.append(row)
    text = table(rows, skipped)
    results_io.write_atomic(out, text)
    sys.stdout.write(text)


if __name__ == "__main__":
    main(sys.argv)
