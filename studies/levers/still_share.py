"""How much an opt-in "stop a robot that stands still" rule could save (issue 12).
usage: still_share.py OUT.md RUN_DIR ...
Reads each run's phenotype cache through quadevo.Run.phenotypes()
(docs/formats.md#phenotypesbin): every episode the run simulated, with its
distance, sim_seconds and flags. An episode that did not fall and ended within
STILL_M of its start is one such a rule targets; a rule that waits WAIT_S of
stillness before it stops can save at most (T - WAIT_S) / T of that episode's
simulated seconds."""
import os
import sys
from pathlib import Path

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
import results_io  # noqa: E402

STILL_M = 0.05      # m, |distance| at the end of the episode
WAIT_S = 3.0        # s of stillness before the rule would stop


def fail(message):
    sys.stderr.write("still_share.py: %s\n" % message)
    sys.exit(2)


def read_records(run):
    try:
        columns = results_io.Run(run).phenotypes()
    except results_io.ResultsError as e:
        fail(str(e))
    return zip(columns["distance"], columns["sim_seconds"], columns["fell"], columns["diverged"])


def episode_seconds(run):
    try:
        return float(results_io.Run(run).config()["episode.seconds"])
    except results_io.ResultsError as e:
        fail("%s (expected a run's config)" % e)
    except (KeyError, TypeError, ValueError):
        fail("%s/config.toml: episode.seconds: expected the episode length in s" % run)


if len(sys.argv) < 3:
    fail("usage: still_share.py OUT.md RUN_DIR ...")
out, runs = Path(sys.argv[1]), [Path(p) for p in sys.argv[2:]]
rows = ["# Simulated time spent on robots that stand still",
        "",
        "Written by `studies/levers/still_share.py` from each run's phenotypes.bin (every episode it simulated). "
        "\"Still\": did not fall and ended within %.0f cm of its start. \"At most saved\": the share of all simulated "
        "robot-seconds a rule that stops a still robot after %.0f s could save, (T − %.0f s) / T of the still episodes' "
        "seconds." % (STILL_M * 100, WAIT_S, WAIT_S),
        "",
        "| run | episodes simulated | robot-seconds | fell: share of seconds | still: episodes | still: share of seconds | at most saved |",
        "|---|---:|---:|---:|---:|---:|---:|"]
for run in runs:
    T = episode_seconds(run)
    total = fell = still = 0.0
    n = n_still = 0
    for distance, sim_seconds, fell_episode, diverged in read_records(run):
        n += 1
        total += sim_seconds
        if fell_episode:
            fell += sim_seconds
        elif not diverged and abs(distance) < STILL_M:
            still += sim_seconds
            n_still += 1
    if total <= 0:
        fail("%s/phenotypes.bin: no simulated seconds (expected at least one episode)" % run)
    saved = still * max(T - WAIT_S, 0.0) / T
    rows.append("| `%s` | %d | %.0f | %.0f %% | %d | %.0f %% | %.0f %% |" % (
        run.relative_to(run.parents[2]) if len(run.parents) > 2 else run, n, total, 100 * fell / total, n_still,
        100 * still / total, 100 * saved / total))
results_io.write_atomic(out, "\n".join(rows) + "\n")
