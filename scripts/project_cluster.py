#!/usr/bin/env python3
"""Project the wall time of a run and of a study on many cores from one
measured generation (docs/distributed.md#projection).

Input: `quadevo bench --json --from RUN` output files (their
generation_batch_samples: each batch as it reached the evaluator, each
episode's control samples, in dispatch order) and the run directories they
were measured from. The model:

- an episode of s samples costs b*s seconds on one worker, b calibrated on
  the measured generation itself: the workers' busy time (workers x wall -
  their idle time at batch ends - the master's own time) over the samples
  it simulated. (The bench's loop rate on its reference trot gives a b 2-4x
  lower: the evolved gaits of a real generation cost more per sample; that
  rate is printed for comparison.);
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
import sys
from pathlib import Path

CORES = [16, 64, 256]


def fail(message):
    sys.stderr.write("project_cluster.py: %s\n" % message)
    sys.exit(2)


def run_config(run_dir):
    """RUN_DIR's config.toml as a quadevo.Config, read by the package (docs/python.md) as the CLI reads it."""
    try:
        import quadevo
    except ImportError as e:
        fail("expected the Python package quadevo, got %s: build it (cmake --build build, docs/python.md) "
             "and run with PYTHONPATH=build/python" % e)
    path = Path(run_dir) / "config.toml"
    if not path.is_file():
        fail("%s: expected a run directory with config.toml" % run_dir)
    try:
        return quadevo.Config.load(path)
    except quadevo.InputError as e:
        fail(str(e))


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
        config = run_config(run_dir)
        substeps = config["episode.physics_substeps"]
        control_samples = config["episode.seconds"] / config["episode.control_dt"]
        generations = config["bp.generations"]
        w = bench["workers"]
        samples = sum(sum(x) for x in bench["generation_batch_samples"])
        busy = w * (bench["generation_seconds"] - bench["generation_master_seconds"]) - bench["generation_idle_worker_seconds"]
        b = busy / samples
        b_trot = substeps / bench["loop_steps_per_s"]
        a = 0.0
        cost = lambda s: a + b * s
        episodes = sum(len(x) for x in bench["generation_batch_samples"])
        model = generation_seconds(bench, cost, w)
        lines += ["## %s" % name, "",
                  "From `%s` (generation %d of `%s`: %d batches, %d episodes simulated; %s evaluator, %d workers, %s)."
                  % (bench_file, bench["generation_measured"], run_dir, len(bench["generation_batch_samples"]),
                     episodes, bench["evaluator"], w, bench["machine"]),
                  "Episode cost: %.3g s per control sample, calibrated on this generation (the reference trot's loop rate gives %.3g); "
                  "master: %.1f us of CPU per episode (an upper bound: it includes its polling while idle) and %.2f s per generation."
                  % (b, b_trot, bench["dispatch_cpu_us_per_episode"], bench["generation_master_seconds"]), "",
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
