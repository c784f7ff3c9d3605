#!/usr/bin/env python3
"""A markdown table of `quadevo bench --json` files, one row per file.
usage: bench_table.py [--levers | --targets | --throughput] OUT.md TITLE BENCH.json ...
--levers adds the exact levers the measured generation ran with (bench's
--phenotype-cache and --dispatch) and the episodes it requested and simulated.
--targets gives the keys that the throughput targets are set on instead: the
projected run, simulated seconds per core-second, loop_to_raw and the
parallel efficiency. --throughput gives the throughput rows alone (raw and
in-loop steps per second, episodes per second, simulated seconds per
core-second), for files measured with --individuals 0."""
import json
import sys
from pathlib import Path

COLUMNS = [("evaluator", "evaluator", "%s"), ("workers", "workers", "%d"),
           ("evals_per_s_1", "episodes/s, 1 local worker", "%.1f"),
           ("evals_per_s_n", "episodes/s, all workers", "%.1f"),
           ("parallel_efficiency", "efficiency", "%.2f"),
           ("dispatch_cpu_us_per_episode", "dispatcher CPU per episode (us)", "%.0f"),
           ("generation_seconds", "generation (s)", "%.1f"),
           ("generation_idle_worker_seconds", "idle at batch ends (worker-s)", "%.2f"),
           ("generation_master_seconds", "master's own (s)", "%.3f")]

LEVERS = [("generation_phenotype_cache", "phenotype cache", "%s"), ("generation_longest_first", "longest first", "%s"),
          ("generation_evaluations", "episodes requested", "%d"), ("generation_simulated", "episodes simulated", "%d")]

TARGETS = [("engine", "engine", "%s"), ("workers", "workers", "%d"),
           ("generation_measured", "measured generation", "%d"),
           ("generation_evaluations", "episodes requested", "%d"), ("generation_simulated", "episodes simulated", "%d"),
           ("generation_seconds", "generation (s)", "%.1f"),
           ("projected_run_seconds", "projected run (s)", "%.0f"),
           ("sim_seconds_per_core_s", "sim_seconds_per_core_s", "%.0f"),
           ("loop_to_raw", "loop_to_raw", "%.2f"), ("parallel_efficiency", "parallel_efficiency", "%.2f")]

THROUGHPUT = [("engine", "engine", "%s"), ("workers", "workers", "%d"),
              ("raw_steps_per_s", "raw steps/s", "%.0f"), ("loop_steps_per_s", "loop steps/s", "%.0f"),
              ("evals_per_s_1", "episodes/s, 1 worker", "%.1f"), ("evals_per_s_n", "episodes/s, all workers", "%.1f"),
              ("sim_seconds_per_core_s", "sim_seconds_per_core_s", "%.0f")]

args = sys.argv[1:]
if args and args[0] == "--throughput":
    COLUMNS = THROUGHPUT
    args = args[1:]
elif args and args[0] == "--targets":
    COLUMNS = TARGETS
    args = args[1:]
elif args and args[0] == "--levers":
    COLUMNS = COLUMNS[:1] + COLUMNS[1:2] + LEVERS + [c for c in COLUMNS if c[0].startswith("generation_")]
    args = args[1:]
if len(args) < 3:
    print(__doc__.strip(), file=sys.stderr)
    sys.exit(2)
out, title, files = Path(args[0]), args[1], args[2:]
def cell(fmt, value):
    if isinstance(value, bool):
        return "on" if value else "off"
    return fmt % value


lines = ["# " + title, "", "Written by `scripts/bench_table.py` from the bench files named in the first column.", "",
         "| file | " + " | ".join(c[1] for c in COLUMNS) + " |", "|---|" + "---:|" * len(COLUMNS)]
def load(f):
    try:
        j = json.loads(Path(f).read_text())
    except (OSError, ValueError) as e:
        print("%s: not a bench JSON file: %s" % (f, e), file=sys.stderr)
        sys.exit(2)
    for key, _, _ in COLUMNS:
        if key not in j:
            print("%s: field '%s' missing (expected the output of `quadevo bench --json`)" % (f, key), file=sys.stderr)
            sys.exit(2)
    return j


for f in files:
    j = load(f)
    lines.append("| `%s` | " % Path(f).name + " | ".join(cell(fmt, j[k]) for k, _, fmt in COLUMNS) + " |")
if COLUMNS[2] == LEVERS[0]:
    # The medians per setting: the VM's speed drifts between runs, so each
    # setting was measured several times, alternating.
    import statistics
    settings = {}
    for f in files:
        j = load(f)
        settings.setdefault((j["generation_phenotype_cache"], j["generation_longest_first"]), []).append(j)
    lines += ["", "| phenotype cache | longest first | runs | episodes simulated | generation (s): median [min–max] | idle at batch ends (worker-s): median |",
              "|---|---|---:|---:|---:|---:|"]
    for (cache, longest), js in sorted(settings.items(), reverse=True):
        t = [j["generation_seconds"] for j in js]
        lines.append("| %s | %s | %d | %d | %.1f [%.1f–%.1f] | %.2f |" % (
            cell("", cache), cell("", longest), len(js), js[0]["generation_simulated"], statistics.median(t), min(t), max(t),
            statistics.median(j["generation_idle_worker_seconds"] for j in js)))
j = load(files[0])
if COLUMNS is THROUGHPUT:
    lines += ["", "Machine: %s." % j["machine"], ""]
else:
    lines += ["", "Machine: %s. Measured generations:" % j["machine"], ""]
    for f in files:
        k = load(f)
        fallen = k.get("generation_population_fallen")
        lines.append("- `%s`: %s, generation %d of `%s`%s." % (
            Path(f).name, k["engine"], k["generation_measured"], k["generation_source"],
            "" if fallen is None else "; %d of its %d bacteria fall before it" % (fallen, k["generation_individuals"])))
    lines.append("")
tmp = out.with_suffix(".tmp")
tmp.write_text("\n".join(lines))
tmp.rename(out)
