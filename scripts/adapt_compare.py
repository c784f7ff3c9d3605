#!/usr/bin/env python3
"""The adaptive controller against each library genome alone (docs/results.md#adaptive-control).

    scripts/adapt_compare.py QUADEVO LIB.json [--seeds 1,2,3,4,5] [--seconds 60] [--jsonl OUT.jsonl] [--out DIR]

For every course below and every terrain seed, runs `quadevo adapt LIB.json`
once adaptively and once per library entry with `--only LABEL`, and prints a
Markdown table per course: mean distance (m) and tilt (deg) over the seeds,
falls, mean active neurons, the estimator's accuracy (all samples / settled)
and the mean number of switches. The terrain seed is the seed of every rough
segment (a second rough segment gets seed + 100) and the episode's --seed.
With --out DIR it also writes DIR/course-X.md for each course run (one
table each, for docs/ pages to show inline) and DIR/raw.jsonl (every run's
`quadevo adapt` JSON), each written aside and then renamed.
"""
import argparse
import json
import os
import statistics
import subprocess
import sys

COURSES = {
    "A (flat/rough)": "course:flat(3m),rough:seed={s}(3m),flat(3m),rough:seed={t}(3m)",
    "B (rough, slope 5)": "course:flat(3m),rough:seed={s}(3m),slope:5(3m),flat(3m)",
    "C (rough, slope 14)": "course:flat(3m),rough:seed={s}(3m),slope:14(3m),flat(3m)",
    "D (rough, slope 20)": "course:flat(3m),rough:seed={s}(3m),slope:20(3m),flat(3m)",
}


def run(quadevo, lib, course, seed, seconds, only=None):
    cmd = [quadevo, "adapt", lib, "--terrain", course, "--seconds", str(seconds), "--seed", str(seed)]
    if only:
        cmd += ["--only", only]
    out = subprocess.run(cmd, capture_output=True, text=True, check=True).stdout
    return json.loads(out)


def write_atomic(path, text):
    tmp = path + ".tmp"
    with open(tmp, "w") as f:
        f.write(text)
    os.replace(tmp, path)


def fmt(values, digits=2):
    if len(values) == 1:
        return f"{values[0]:.{digits}f}"
    return f"{statistics.mean(values):.{digits}f} ± {statistics.stdev(values):.{digits}f}"


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("quadevo")
    ap.add_argument("library")
    ap.add_argument("--seeds", default="1,2,3,4,5")
    ap.add_argument("--seconds", type=float, default=60.0)
    ap.add_argument("--jsonl", default="")
    ap.add_argument("--courses", default="", help="comma-separated course keys (A,B,C,D); default all")
    ap.add_argument("--out", default="", help="directory for course-X.md tables and raw.jsonl")
    a = ap.parse_args()
    if a.out:
        os.makedirs(a.out, exist_ok=True)
    raw = []
    seeds = [int(s) for s in a.seeds.split(",")]
    labels = [e["label"] for e in json.loads(subprocess.run(
        [a.quadevo, "library", "show", a.library, "--json"], capture_output=True, text=True, check=True).stdout)["entries"]]
    sink = open(a.jsonl, "w") if a.jsonl else None
    wanted = [k for k in COURSES if not a.courses or k[0] in a.courses.split(",")]
    for name in wanted:
        template = COURSES[name]
        lines = [f"### Course {name}: `{template.format(s='S', t='S+100')}`, {a.seconds:g} s, seeds {a.seeds}", "",
                 "| controller | distance (m) | tilt (deg) | falls | mean active neurons | estimator accuracy (all / settled) | switches |",
                 "| --- | --- | --- | --- | --- | --- | --- |"]
        print("\n" + "\n".join(lines))
        for only in [None] + labels:
            rows = []
            for s in seeds:
                course = template.format(s=s, t=s + 100)
                d = run(a.quadevo, a.library, course, s, a.seconds, only)
                rows.append(d)
                line = json.dumps({"course": name, "seed": s, "controller": only or "adaptive", "result": d})
                raw.append(line)
                if sink:
                    sink.write(line + "\n")
            dist = [d["distance"] for d in rows]
            tilt = [d["tilt"] for d in rows]
            falls = sum(1 for d in rows if d["fell"])
            neurons = [d["active_neurons"]["mean"] for d in rows]
            acc = [d["estimator"]["accuracy"] for d in rows]
            settled = [d["estimator"]["settled_accuracy"] for d in rows if d["estimator"]["settled_accuracy"] is not None]
            switches = [len(d["switches"]) for d in rows]
            label = "**adaptive**" if only is None else f"`{only}` alone"
            row = (f"| {label} | {fmt(dist)} | {fmt(tilt)} | {falls}/{len(rows)} | {fmt(neurons, 1)} | "
                   f"{fmt(acc)} / {fmt(settled) if settled else '-'} | {fmt(switches, 1)} |")
            lines.append(row)
            print(row)
            sys.stdout.flush()
        if a.out:
            write_atomic(os.path.join(a.out, f"course-{name[0]}.md"),
                         "\n".join(lines) + f"\n\nWritten by `scripts/adapt_compare.py` with library `{a.library}`.\n")
    if sink:
        sink.close()
    if a.out:
        write_atomic(os.path.join(a.out, "raw.jsonl"), "\n".join(raw) + "\n")


if __name__ == "__main__":
    main()
