"""quadevo.Run and quadevo.Study read run and study directories through the C++ readers."""
import csv
import json
import os
import shutil
import tempfile
import unittest

import quadevo
from qtest import GOLDEN, cli

RUN = os.path.join(GOLDEN, "paper-flat-s1")


class RunTest(unittest.TestCase):
    def test_a_committed_run(self):
        run = quadevo.Run(RUN)
        self.assertEqual(run.config["bp.individuals"], 20)
        self.assertEqual(run.config["episode.engine"], "mujoco")
        self.assertEqual(run.best, quadevo.Genome.load(os.path.join(RUN, "best.json")))
        self.assertEqual(run.best_result, run.best.meta["result"])
        self.assertEqual(run.checkpoint_generation, 20)
        with open(os.path.join(RUN, "generations.csv")) as f:
            rows = list(csv.DictReader(f))
        gens = run.generations
        self.assertEqual(len(gens), len(rows))
        for got, want in zip(gens, rows):
            self.assertEqual(got["generation"], int(want["generation"]))
            self.assertEqual(got["best"], float(want["best_fitness"]))
            self.assertEqual(got["neurons_per_joint"], [int(n) for n in want["best_neurons_per_joint"].split(";")])
        self.assertEqual(gens[-1]["best"], run.best_result["fitness"])
        # The run's best replays in its own config to what it recorded.
        score = quadevo.simulate(run.best, config=run.config)
        self.assertEqual(score["fitness"], run.best_result["fitness"])

    def test_generations_frame_needs_pandas(self):
        try:
            import pandas  # noqa: F401
        except ImportError:
            with self.assertRaises(ImportError):
                quadevo.generations_frame(RUN)
            return
        frame = quadevo.generations_frame(RUN)
        self.assertEqual(len(frame), len(quadevo.Run(RUN).generations))

    def test_the_phenotype_cache(self):
        run = quadevo.Run(RUN)
        episodes = run.phenotypes()
        n = len(episodes["fitness"])
        # One record per simulated episode whose oscillator stayed bounded (only those are cached).
        self.assertEqual(run.total_simulated, sum(g["simulated"] for g in run.generations))
        self.assertLessEqual(n, run.total_simulated)
        self.assertGreater(n, run.total_simulated * 0.9)
        self.assertEqual(sorted(episodes), ["distance", "diverged", "fell", "fitness", "remaining", "samples",
                                            "sim_seconds", "tilt"])
        self.assertTrue(all(len(column) == n for column in episodes.values()))
        seconds = run.config["episode.seconds"]
        self.assertTrue(((episodes["sim_seconds"] > 0) & (episodes["sim_seconds"] <= seconds + 1e-9)).all())
        # A robot that did not fall ran the whole episode.
        standing = ~episodes["fell"] & ~episodes["diverged"]
        self.assertTrue((abs(episodes["sim_seconds"][standing] - seconds) < 1e-9).all())
        # The best's episode is among them, with its recorded score.
        at = list(episodes["fitness"]).index(run.best_result["fitness"])
        self.assertEqual(episodes["distance"][at], run.best_result["distance"])
        self.assertEqual(int(episodes["samples"][at]), run.best_result["samples"])

    def test_a_phenotype_cache_that_is_not_the_runs(self):
        with tempfile.TemporaryDirectory() as tmp:
            run = os.path.join(tmp, "run")
            shutil.copytree(RUN, run)
            os.remove(os.path.join(run, "phenotypes.bin"))
            with self.assertRaisesRegex(quadevo.InputError, "phenotypes.bin.*rebuilds it"):
                quadevo.Run(run).phenotypes()
            # Another world's cache: the same file under a config with one key changed.
            shutil.copy(os.path.join(RUN, "phenotypes.bin"), run)
            with open(os.path.join(run, "config.toml"), "a") as f:
                f.write("\n")
            with self.assertRaisesRegex(quadevo.InputError, "phenotypes.bin: header.*another world"):
                quadevo.Run(run).phenotypes()
            with open(os.path.join(run, "phenotypes.bin"), "wb") as f:
                f.write(b"not a cache")
            with self.assertRaisesRegex(quadevo.InputError, "phenotypes.bin: header"):
                quadevo.Run(run).phenotypes()

    def test_no_run_raises_input_error(self):
        with tempfile.TemporaryDirectory() as tmp:
            with self.assertRaises(quadevo.InputError):
                quadevo.Run(tmp)
            with self.assertRaises(quadevo.InputError):
                quadevo.Study(tmp)


STUDY = """name = "tiny"
seeds = [1, 2]
[[group]]
name = "flat"
preset = "quick"
[group.set]
bp.individuals = 2
bp.generations = 1
bp.clones = 1
bp.infections = 1
episode.seconds = 0.2
"""


class StudyTest(unittest.TestCase):
    def test_a_tiny_study(self):
        tmp = tempfile.mkdtemp(dir=os.environ.get("TMPDIR"))
        try:
            path = os.path.join(tmp, "tiny.toml")
            with open(path, "w") as f:
                f.write(STUDY)
            planned = quadevo.Study.from_file(path)  # the file alone: its groups, no runs
            self.assertIsNone(planned.dir)
            self.assertEqual(planned.groups[0]["seeds"], [1, 2])
            with self.assertRaises(quadevo.InputError):
                planned.runs()
            out = os.path.join(tmp, "study")
            status, _, err = cli("study", path, "--out", out, "--workers", "1")
            self.assertEqual(status, 0, err)
            status, _, err = cli("study", "summarize", out)
            self.assertEqual(status, 0, err)
            study = quadevo.Study(out)
            # Its status, as the CLI prints it; every run finished, none left.
            status, text, err = cli("study", "status", out, "--json")
            self.assertEqual(status, 0, err)
            self.assertEqual(study.status(), json.loads(text))
            self.assertEqual(study.status()["finished"], 2)
            self.assertEqual(study.status()["seconds_left"], 0.0)
            self.assertEqual([c["state"] for c in study.status()["cells"]], ["finished", "finished"])
            self.assertEqual(study.name, "tiny")
            self.assertEqual([g["name"] for g in study.groups], ["flat"])
            self.assertEqual([c["name"] for c in study.cells], ["flat-s1", "flat-s2"])
            runs = study.runs()
            self.assertEqual(len(runs), 2)
            self.assertTrue(all(r.finished for r in runs))
            rows = study.summary()
            self.assertEqual([r["run"] for r in rows], ["flat-s1", "flat-s2"])
            with open(os.path.join(out, "summary.csv")) as f:
                want = list(csv.DictReader(f))
            for row in rows:  # every column of summary.csv, under its own name
                self.assertEqual(sorted(set(want[0]) - set(row)), [])
            for row, run, csv_row in zip(rows, runs, want):
                self.assertEqual(row["status"], "finished")
                self.assertEqual(row["best_fitness"], run.best_result["fitness"])
                self.assertEqual(row["best_fitness"], float(csv_row["best_fitness"]))
            # The file by itself, as the analysis scripts read a copy of it.
            summary = os.path.join(out, "summary.csv")
            self.assertEqual(quadevo.read_summary(summary), rows)
            with open(summary) as f:
                header = f.readline()
            with open(os.path.join(tmp, "short.csv"), "w") as f:
                f.write(header.replace(",status,", ","))
            with self.assertRaisesRegex(quadevo.InputError, "short.csv: header: expected the columns"):
                quadevo.read_summary(os.path.join(tmp, "short.csv"))
            with self.assertRaisesRegex(quadevo.InputError, "nosuch.csv"):
                quadevo.read_summary(os.path.join(tmp, "nosuch.csv"))
        finally:
            shutil.rmtree(tmp)


if __name__ == "__main__":
    unittest.main()
