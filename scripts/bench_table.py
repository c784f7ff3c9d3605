#!/usr/bin/env python3
"""A markdown table of `quadevo bench --json` files, one row per file.
usage: bench_table.py OUT.md TITLE BENCH.json ..."""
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

out, title, files = Path(sys.argv[1]), sys.argv[2], sys.argv[3:]
lines = ["# " + title, "", "Written by `scripts/bench_table.py` from the bench files named in the first column.", "",
         "| file | " + " | ".join(c[1] for c in COLUMNS) + " |", "|---|" + "---:|" * len(COLUMNS)]
for f in files:
    j = json.loads(Path(f).read_text())
    lines.append("| `%s` | " % Path(f).name + " | ".join(fmt % j[k] for k, _, fmt in COLUMNS) + " |")
j = json.loads(Path(files[0]).read_text())
lines += ["", "Machine: %s; engine: %s; measured generation %d of `%s`." % (j["machine"], j["engine"], j["generation_measured"], j["generation_source"]), ""]
tmp = out.with_suffix(".tmp")
tmp.write_text("\n".join(lines))
tmp.rename(out)
