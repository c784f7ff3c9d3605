#!/usr/bin/env python3
"""results_io.py on its fixture (tests/data/scripts/results_io/slopes: the
summary.csv rows and run files of two runs of the slopes study, one started
from a seed genome, one from random genomes) and on synthetic record files: a
run's config.toml, best.json, generations.csv and seed_genome.json read
through the quadevo package as a Config, Genomes (None without a seed genome)
and quadevo.Run's rows, equal to what the package reads itself; a study's
summary rows (quadevo.read_summary's) and runs, all or by status; a raw
record file reads the same plain and gzipped, under either name, with its
line numbers; every missing or malformed file raises ResultsError naming it
and what was expected (the package's InputError message for a run or summary
file; the line, for a record), and a script exits with status 2 on it;
without the package, reading a run or summary says to build it and set
PYTHONPATH=build/python (status 2 in a script), while records still read.
usage: test_results_io.py SOURCE_DIR (with PYTHONPATH=build/python)"""
import gzip
import json
import os
import subprocess
import sys
import tempfile

root = sys.argv[1]
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import quadevo  # noqa: E402  (PYTHONPATH=build/python: the test needs the package)
import results_io  # noqa: E402
from results_io import ResultsError  # noqa: E402

fixture = os.path.join(root, "tests", "data", "scripts", "results_io", "slopes")
failures = []


def check(cond, what):
    if not cond:
        failures.append(what)


def raises(what, says, fn, *args):
    """FN(*ARGS) must raise ResultsError whose text contains every string of SAYS."""
    try:
        fn(*args)
    except ResultsError as e:
        missing = [s for s in says if s not in str(e)]
        check(not missing, f"{what}: {e} does not say {missing}")
        return
    except Exception as e:  # noqa: BLE001
        failures.append(f"{what}: raised {e!r}, expected ResultsError")
        return
    failures.append(f"{what}: raised nothing, expected ResultsError")


# --- a study and its runs ---------------------------------------------------------
study = results_io.Study(fixture)
rows = study.summary()
check([r["run"] for r in rows] == ["slope14-s1", "ode-long-20-oscillation-s1"], f"summary runs {[r['run'] for r in rows]}")
check(rows and rows[0]["status"] == "finished" and rows[0]["group"] == "slope14", f"summary row 0 {rows[:1]}")
runs = study.runs()
check([r.name for r in runs] == ["slope14-s1", "ode-long-20-oscillation-s1"], f"runs {[r.name for r in runs]}")
check(len(study.runs("finished")) == 2, "runs('finished'): expected both")
check(study.runs("running") == [], "runs('running'): expected none")

random_start, seeded = study.run("slope14-s1"), study.run("ode-long-20-oscillation-s1")
check(rows[0]["seed"] == 1 and rows[0]["fell"] in (True, False) and isinstance(rows[0]["distance"], float),
      f"summary row 0 typed: {rows[:1]}")
check(rows == quadevo.read_summary(os.path.join(fixture, "summary.csv")), "summary: expected quadevo.read_summary's rows")
config = seeded.config()
check(isinstance(config, quadevo.Config), f"config: a {type(config)}, expected a quadevo.Config")
check(config["episode.seconds"] == 10.0, f"config episode.seconds {config['episode.seconds']}")
check(config["bp.seed_genome"].endswith("seed_genome.json"), f"config bp.seed_genome {config['bp.seed_genome']}")
check("engine = " in seeded.config_text(), "config_text: expected the file's text")
best = random_start.best()
check(best == quadevo.Genome.load(os.path.join(fixture, "runs", "slope14-s1", "best.json")), "best: expected best.json")
check(best.joints > 0 and best.meta.get("result"), f"best.json: {best.joints} joints, meta {sorted(best.meta)}")
gens = seeded.generations()
check(gens == quadevo.Run(os.path.join(fixture, "runs", "ode-long-20-oscillation-s1")).generations,
      "generations: expected quadevo.Run's rows")
check(len(gens) == 40 and gens[0]["generation"] == 0 and isinstance(gens[0]["best"], float),
      f"generations: {len(gens)} rows, first {gens[:1]}")
seed = seeded.seed_genome()
check(isinstance(seed, quadevo.Genome) and seed.joints > 0, "seed_genome of a seeded run")
check(random_start.seed_genome() is None, "seed_genome of a run from random genomes: expected None")
check(random_start.has("best.json") and not random_start.has("phenotypes.bin"), "has()")
check(random_start.require("config.toml", "best.json") is random_start, "require() of present files")

with tempfile.TemporaryDirectory() as tmp:
    empty = results_io.Run(tmp)
    raises("require() of a missing best.json", [tmp, "best.json"], empty.require, "best.json")
    raises("best() of a folder without it", [tmp, "best.json"], empty.best)
    raises("generations() of a folder without it", ["generations.csv"], empty.generations)

    broken = os.path.join(tmp, "broken")
    os.makedirs(broken)
    with open(os.path.join(broken, "config.toml"), "w") as f:
        f.write("[episode\nseconds = 10\n")
    with open(os.path.join(broken, "best.json"), "w") as f:
        f.write("{not json")
    with open(os.path.join(broken, "generations.csv"), "w") as f:
        f.write("when,what\n1,2\n")
    with open(os.path.join(broken, "seed_genome.json"), "w") as f:
        f.write("[]")
    raises("a config.toml that is not TOML", [os.path.join(broken, "config.toml") + ":1:", "expected valid TOML"],
           results_io.Run(broken).config)
    raises("a best.json that is not JSON", [os.path.join(broken, "best.json"), "expected valid JSON"],
           results_io.Run(broken).best)
    raises("a generations.csv without its columns", [os.path.join(broken, "generations.csv"), "best_fitness"],
           results_io.Run(broken).generations)
    raises("a seed_genome.json that is no genome", [os.path.join(broken, "seed_genome.json"), "expected"],
           results_io.Run(broken).seed_genome)

    no_status = os.path.join(tmp, "study")
    os.makedirs(no_status)
    with open(os.path.join(no_status, "summary.csv"), "w") as f:
        f.write("group,run,seed\na,a-s1,1\n")
    raises("a summary.csv without status", [os.path.join(no_status, "summary.csv"), "header: expected the columns"],
           results_io.Study(no_status).summary)
    raises("a study without summary.csv", [os.path.join(tmp, "summary.csv"), "expected a study's summary.csv"],
           results_io.Study(tmp).summary)
    # a script prints it and exits with status 2
    chain = os.path.join(root, "studies", "slopes", "chain_table.py")
    done = subprocess.run([sys.executable, chain, os.path.join(no_status, "summary.csv"), os.path.join(tmp, "c.md"), "a"],
                          capture_output=True, text=True)
    check(done.returncode == 2 and "summary.csv: header: expected the columns" in done.stderr,
          f"chain_table.py on a bad summary: status {done.returncode}, {done.stderr!r}")

    # --- without the package (isolated: no PYTHONPATH, no site-packages; -B: no __pycache__) ---
    here = os.path.dirname(os.path.abspath(__file__))
    probe = ("import sys; sys.path.insert(0, %r); import results_io\n"
             "print(len(results_io.read_records(%r)))\n"
             "try:\n    results_io.Study(%r).summary()\nexcept results_io.ResultsError as e:\n    print(e)\n"
             % (here, os.path.join(root, "tests", "data", "scripts", "where_runs_end", "handover-s1-test", "raw.jsonl"),
                fixture))
    done = subprocess.run([sys.executable, "-I", "-S", "-B", "-c", probe], capture_output=True, text=True)
    said = done.stdout.splitlines()
    check(done.returncode == 0 and len(said) == 2 and int(said[0]) > 0 and "import quadevo" in said[1]
          and "PYTHONPATH=build/python" in said[1], f"without the package: {done.returncode}, {done.stdout!r} {done.stderr!r}")
    done = subprocess.run([sys.executable, "-I", "-S", "-B", chain, os.path.join(fixture, "summary.csv"),
                           os.path.join(tmp, "c.md"), "slope14"], capture_output=True, text=True)
    check(done.returncode == 2 and "PYTHONPATH=build/python" in done.stderr,
          f"chain_table.py without the package: status {done.returncode}, {done.stderr!r}")

    # --- raw record files ---------------------------------------------------------
    records = [{"course": "D (rough, slope 20)", "seed": s, "controller": "adaptive", "result": {"fell": s % 2 == 0}}
               for s in (1, 2, 3)]
    text = json.dumps(records[0]) + "\n\n" + "\n".join(json.dumps(r) for r in records[1:]) + "\n"
    plain = os.path.join(tmp, "plain", "raw.jsonl")
    zipped = os.path.join(tmp, "zipped", "raw.jsonl.gz")
    for path in (plain, zipped):
        os.makedirs(os.path.dirname(path))
    with open(plain, "w") as f:
        f.write(text)
    with gzip.GzipFile(zipped, "wb", mtime=0) as f:
        f.write(text.encode())
    check(results_io.read_records(plain) == records, "read_records of a plain raw.jsonl")
    check(results_io.read_records(zipped) == records, "read_records of a raw.jsonl.gz")
    # each name reads its twin where only that one exists
    check(results_io.read_records(zipped[:-3]) == records, "read_records(raw.jsonl) where only raw.jsonl.gz is")
    check(results_io.read_records(plain + ".gz") == records, "read_records(raw.jsonl.gz) where only raw.jsonl is")
    check(results_io.existing(zipped[:-3]) == zipped, "existing(raw.jsonl) -> raw.jsonl.gz")
    check(results_io.existing(plain) == plain, "existing(a present file) -> itself")
    check([n for n, _ in results_io.numbered_records(zipped)] == [1, 3, 4], "numbered_records: the blank line 2 skipped")
    check(results_io.find_records(tmp) == sorted([plain, zipped]), f"find_records: {results_io.find_records(tmp)}")

    with open(plain, "a") as f:
        f.write("{\"course\": \n")
    raises("a line that is not JSON", [plain + ":5", "one JSON object a line"], results_io.read_records, plain)
    missing = os.path.join(tmp, "nosuch", "raw.jsonl")
    raises("a missing record file", [missing], results_io.read_records, missing)
    with open(os.path.join(tmp, "bad.jsonl.gz"), "wb") as f:
        f.write(b"not gzip")
    raises("a .gz that is not gzip", ["bad.jsonl.gz"], results_io.read_records, os.path.join(tmp, "bad.jsonl.gz"))

    out = os.path.join(tmp, "out.md")
    results_io.write_atomic(out, "table\n")
    check(open(out).read() == "table\n" and not os.path.exists(out + ".tmp"), "write_atomic")

for f in failures:
    print("FAIL:", f)
sys.exit(1 if failures else 0)
