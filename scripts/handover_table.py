#!/usr/bin/env python3
"""The handover-state comparison: the adaptive controller's crossings and
falls per course, for the same library under each `quadevo adapt
--handover` mode, from the raw.jsonl files that scripts/adapt_compare.py
wrote (DIR/validation/raw.jsonl and DIR/test/raw.jsonl).

    usage: handover_table.py OUT.md LABEL=HANDOVER=DIR [...]

LABEL names the library, HANDOVER the mode the runs in DIR used (the file's
own `params.handover` is checked where it is recorded; runs written before
the option existed are "shared"). A run counts as crossed by adapt_compare's
rule (no fall, the torso 0.5 m onto the last segment).
"""
import json
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from adapt_compare import crossed, write_atomic  # noqa: E402

COURSES = ["A", "B", "C", "D"]


def load(path, handover):
    try:
        lines = open(path).read().splitlines()
    except OSError as e:
        sys.stderr.write(f"handover_table.py: {path}: expected adapt_compare.py's raw.jsonl, got {e.strerror}\n")
        sys.exit(2)
    out = {}
    for n, line in enumerate(lines, 1):
        try:
            rec = json.loads(line)
            if rec["controller"] != "adaptive":
                continue
            d = rec["result"]
            got = d.get("params", {}).get("handover", "shared")
            if got != handover:
                sys.stderr.write(f"handover_table.py: {path}:{n}: params.handover: expected {handover}, got {got}\n")
                sys.exit(2)
            out.setdefault(rec["course"][0], []).append(d)
        except (ValueError, KeyError, TypeError, IndexError) as e:
            sys.stderr.write(f"handover_table.py: {path}:{n}: expected a record with controller and result, got {e!r}\n")
            sys.exit(2)
    return out


def cell(rows):
    if not rows:
        return "–"
    over = sum(1 for d in rows if crossed(d))
    falls = sum(1 for d in rows if d["fell"])
    return f"{over}/{len(rows)} ({falls} {'fall' if falls == 1 else 'falls'})"


def main():
    if len(sys.argv) < 3:
        sys.stderr.write(__doc__)
        sys.exit(2)
    out, specs = sys.argv[1], sys.argv[2:]
    lines = ["# The handover state: the same libraries, each switch's incoming oscillator started three ways",
             "",
             "Written by `scripts/handover_table.py` from the raw.jsonl files of the folders named below "
             "(scripts/adapt_compare.py, 60 s, `--hold-steeper --incline-window 0.5 --slope-from-rough-dwell 0.3`). "
             "Each cell: the adaptive controller's runs that crossed the course, of the terrain seeds, and its falls.",
             ""]
    lines += ["| seeds | library | handover | " + " | ".join(f"course {c}" for c in COURSES) + " |",
              "|---|---|---|" + "---:|" * len(COURSES)]
    for part, seeds in (("test", "test 1-10"), ("validation", "validation 11-20")):
        for spec in specs:
            try:
                label, handover, folder = spec.split("=", 2)
            except ValueError:
                sys.stderr.write(f"handover_table.py: {spec}: expected LABEL=HANDOVER=DIR\n")
                sys.exit(2)
            per = load(os.path.join(folder, part, "raw.jsonl"), handover)
            lines.append(f"| {seeds} | {label} | {handover} | " + " | ".join(cell(per.get(c, [])) for c in COURSES) + " |")
    lines.append("")
    lines.append("Folders: " + ", ".join(f"`{s.split('=', 2)[2]}` ({s.split('=', 2)[1]})" for s in specs) + ". "
                 "Each was made by `scripts/slopes_library.sh QUADEVO DIR SLOPE14_RUN SLOPE20_RUN FLAG...` with the flags "
                 "above and, but for the shared folders (made before the option), `--handover MODE`.")
    write_atomic(out, "\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
