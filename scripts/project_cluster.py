#!/usr/bin/env python3
"""Project the wall time of a run and of a study on many cores from one
measured generation (docs/distributed.md#projection).

Input: `quadevo bench --json --from RUN` output files (their
generation_batch_samples: each batch as it reached the evaluator, each
episode's control samples, in dispatch order) and the run directories they
were measured from. The model:

- an episode of s samples costs a + b*s seconds on one core, with b from the
  bench's loop rate (physics steps/s in full episodes) and a from its
  one-worker rate on full-length walking episodes;
- a batch on W worker ranks takes what greedy dispatch in the recorded order
  gives (each free worker takes the next episode), and no less than the
  master's dispatch CPU per episode times the batch;
- a generation adds the master's own measured seconds (the algorithm, the
  cache, the files), and a run is N_gen + 1 such generations, as bench
  projects it.

The model is checked against the measured generation on the bench's own
worker count (the "check" rows). Output: a markdown file.

usage: project_cluster.py OUT.md NAME=BENCH.json:RUN_DIR:RUNS_IN_STUDY ...
"""
import heapq
import json
import re
import sys
from pathlib import Path

CORES = [16, 64, 256]


def config_value(run_dir, key, default):
    text = (Path(run_dir) / "config.toml").read_text()
    m = re.search(r"^%s = ([0-9.e+-]+)" % re.escape(key), text, re.M)
    return float(m.group(1)) if m else default


def batch_seconds(costs, workers, dispatch):
    free = [0.0] * min(workers, len(costs))
    heapq.heapify(free)
    end = 0.0
    for c in costs:
        t = heapq.heappop(free) + c
        end = max(end, t)
        heapq.heappush(free, t)
    return max(end, dispatch * len(costs))


def generation_seconds(bench, cost, workers):
    dispatch = bench["dispatch_cpu_us_per_episode"] * 1e-6
    batches = sum(batch_seconds([cost(s) for s in b], workers, dispatch) for b in bench["generation_batch_samples"])
    return batches + bench["generation_master_seconds"]


def hours(seconds):
    return "%.2f h" % (seconds / 3600.0) if seconds >= 3600 else "%.1f min" % (seconds / 60.0)


def main():
    out = Path(sys.argv[1])
    lines = ["# Projected wall times on many cores", "",
             "Written by `scripts/project_cluster.py` from the committed bench files below "
             "(docs/distributed.md#projection explains the model). One core is the master's; "
             "the others are worker ranks.", ""]
    for spec in sys.argv[2:]:
        name, rest = spec.split("=", 1)
        bench_file, run_dir, runs = rest.split(":")
        runs = int(runs)
        bench = json.loads(Path(bench_file).read_text())
        substeps = config_value(run_dir, "physics_substeps", 1)
        control_samples = config_value(run_dir, "seconds", 10.0) / config_value(run_dir, "control_dt", 0.01)
        generations = int(config_value(run_dir, "generations", 50))
        b = substeps / bench["loop_steps_per_s"]
        a = max(0.0, 1.0 / bench["evals_per_s_1"] - b * control_samples)
        cost = lambda s: a + b * s
        episodes = sum(len(x) for x in bench["generation_batch_samples"])
        w = bench["workers"]
        model = generation_seconds(bench, cost, w)
        lines += ["## %s" % name, "",
                  "From `%s` (generation %d of `%s`: %d batches, %d episodes simulated; %s evaluator, %d workers, %s)."
                  % (bench_file, bench["generation_measured"], run_dir, len(bench["generation_batch_samples"]),
                     episodes, bench["evaluator"], w, bench["machine"]),
                  "Episode cost: %.4f s + %.3g s per control sample; master: %.1f us per episode and %.2f s per generation."
                  % (a, b, bench["dispatch_cpu_us_per_episode"], bench["generation_master_seconds"]), "",
                  "| cores | worker ranks | one generation | one run (%d + 1 generations) | %d runs in one job | %d runs as a job array |"
                  % (generations, runs, runs),
                  "|---:|---:|---:|---:|---:|---:|",
                  "| check: measured | %d | %s | | | |" % (w, hours(bench["generation_seconds"])),
                  "| check: model | %d | %s | | | |" % (w, hours(model))]
        for cores in CORES:
            g = generation_seconds(bench, cost, cores - 1)
            run = (generations + 1) * g
            per_job = cores // runs
            array = (generations + 1) * generation_seconds(bench, cost, per_job - 1) if per_job >= 2 else None
            lines.append("| %d | %d | %s | %s | %s | %s |" % (cores, cores - 1, hours(g), hours(run), hours(runs * run),
                                                              hours(array) + " (%d cores each)" % per_job if array else "—"))
        lines.append("")
    tmp = out.with_suffix(out.suffix + ".tmp")
    tmp.write_text("\n".join(lines))
    tmp.rename(out)


if __name__ == "__main__":
    main()
