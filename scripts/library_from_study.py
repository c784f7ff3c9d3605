#!/usr/bin/env python3
"""Build an adaptive controller library from a study's best genomes, each slot
filled by measured performance on validation terrains, not by the label its
run was evolved for (docs/results.md#adaptive-control).

    scripts/library_from_study.py QUADEVO STUDY_DIR OUT_DIR [--slots flat,rough,slope:5,slope:14]
                                  [--seeds 11,12,...,20] [--seconds 60] [--jobs 2]

Candidates: every run of STUDY_DIR/summary.csv whose status is "finished",
read by the Python package quadevo (docs/python.md: PYTHONPATH=build/python).
Each slot is validated on its own terrain, with the episode's --seed and every
rough segment's seed set to each validation seed:
    flat        flat
    rough       rough:seed=S              (the courses' 3 cm bumps)
    slope:A     course:flat(3m),slope:A(9m)   (from level ground onto the slope)
Every candidate walks every slot's terrain alone (`quadevo adapt --only`, ODE,
the paper's engine) for each seed. A slot takes the candidate with the fewest
falls, then the longest mean distance (then the run name, for a tie).
Writes, each aside and then renamed:
    OUT_DIR/validation.jsonl   every validation run's `quadevo adapt` JSON
    OUT_DIR/selection.md       per slot and candidate: falls, mean distance and tilt; the choice in bold
    OUT_DIR/library.json       the chosen genome of each slot, labelled with the slot
Then compare it on the test seeds (1-10, which the selection never saw):
    studies/adapt/adapt_compare.py QUADEVO OUT_DIR/library.json --seeds 1,...,10 --out OUT_DIR/test
"""
import argparse
import concurrent.futures
import json
import os
import statistics
import subprocess
import sys
import tempfile


def fail(message):
    sys.stderr.write(f"library_from_study.py: {message}\n")
    sys.exit(2)


def terrain_of(slot, seed):
    if slot == "flat":
        return "flat"
    if slot == "rough":
        return f"rough:seed={seed}"
    if slot.startswith("slope:"):
        return f"course:flat(3m),{slot}(9m)"
    fail(f"--slots: unknown slot '{slot}' (expected flat, rough or slope:ANGLE)")


def write_atomic(path, text):
    tmp = path + ".tmp"
    with open(tmp, "w") as f:
        f.write(text)
    os.replace(tmp, path)


def quadevo(binary, *args):
    done = subprocess.run([binary, *args], capture_output=True, text=True)
    if done.returncode != 0:
        fail(f"{binary} {' '.join(args)} failed ({done.returncode}): {done.stderr.strip()}")
    return done.stdout


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("quadevo")
    ap.add_argument("study")
    ap.add_argument("out")
    ap.add_argument("--slots", default="flat,rough,slope:5,slope:14")
    ap.add_argument("--seeds", default="11,12,13,14,15,16,17,18,19,20")
    ap.add_argument("--seconds", type=float, default=60.0)
    ap.add_argument("--jobs", type=int, default=2)
    a = ap.parse_args()
    slots = a.slots.split(",")
    seeds = [int(s) for s in a.seeds.split(",")]
    summary = os.path.join(a.study, "summary.csv")
    try:
        import quadevo as package  # the Python package; quadevo() here runs the CLI
    except ImportError as e:
        fail(f"expected the Python package quadevo, got {e}: build it (cmake --build build, docs/python.md) "
             "and run with PYTHONPATH=build/python")
    if not os.path.isfile(summary):
        fail(f"{summary}: expected a study's summary.csv (`quadevo study summarize` writes it), got no such file")
    try:
        runs = [r["run"] for r in package.read_summary(summary) if r["status"] == "finished"]
    except package.InputError as e:
        fail(str(e))
    if not runs:
        fail(f"{summary}: no finished run")
    for slot in slots:
        terrain_of(slot, 0)
    os.makedirs(a.out, exist_ok=True)

    with tempfile.TemporaryDirectory() as scratch:
        # One single-entry library per candidate; --only pins it whatever its label.
        single = {}
        for run in runs:
            single[run] = os.path.join(scratch, run + ".json")
            quadevo(a.quadevo, "library", "add", single[run], os.path.join(a.study, "runs", run), "--label", "flat")
        jobs = [(slot, run, s) for slot in slots for run in runs for s in seeds]

        def walk(job):
            slot, run, s = job
            out = quadevo(a.quadevo, "adapt", single[run], "--only", "flat", "--terrain", terrain_of(slot, s),
                          "--seconds", str(a.seconds), "--seed", str(s))
            return job, json.loads(out)

        with concurrent.futures.ThreadPoolExecutor(max_workers=a.jobs) as pool:
            results = dict(pool.map(walk, jobs))

    raw = [json.dumps({"slot": slot, "run": run, "seed": s, "result": results[(slot, run, s)]}) for slot, run, s in jobs]
    lines = [f"# Library slots filled from `{a.study}` by validation",
             "",
             f"Written by `scripts/library_from_study.py`: every finished run's best genome walked each slot's terrain "
             f"alone (`quadevo adapt --only`, ODE, {a.seconds:g} s, seeds {a.seeds}). A slot takes the fewest falls, then "
             f"the longest mean distance; the choice is in bold.",
             "",
             "| slot | validation terrain | candidate | falls | distance (m) | tilt (deg) |",
             "| --- | --- | --- | --- | --- | --- |"]
    chosen = {}
    for slot in slots:
        scored = []
        for run in runs:
            rs = [results[(slot, run, s)] for s in seeds]
            falls = sum(1 for r in rs if r["fell"])
            dist = statistics.mean(r["distance"] for r in rs)
            tilt = statistics.mean(r["tilt"] for r in rs)
            scored.append((falls, -dist, run, tilt))
        scored.sort()
        chosen[slot] = scored[0][2]
        for falls, neg_dist, run, tilt in sorted(scored, key=lambda x: x[2]):
            name = f"**{run}**" if run == chosen[slot] else run
            lines.append(f"| `{slot}` | `{terrain_of(slot, 'S')}` | {name} | {falls}/{len(seeds)} | {-neg_dist:.2f} | {tilt:.2f} |")

    library = os.path.join(a.out, "library.json")
    tmp_lib = library + ".tmp"
    if os.path.exists(tmp_lib):
        os.remove(tmp_lib)
    for slot in slots:
        quadevo(a.quadevo, "library", "add", tmp_lib, os.path.join(a.study, "runs", chosen[slot]), "--label", slot)
    write_atomic(os.path.join(a.out, "validation.jsonl"), "\n".join(raw) + "\n")
    write_atomic(os.path.join(a.out, "selection.md"), "\n".join(lines) + "\n")
    os.replace(tmp_lib, library)
    for slot in slots:
        print(f"{slot}: {chosen[slot]}")


if __name__ == "__main__":
    main()
