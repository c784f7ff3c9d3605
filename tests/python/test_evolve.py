"""quadevo.evolve and quadevo.resume: a run started from Python is the CLI's
run directory byte for byte, less wall times; one stopped by its progress
callback resumes to the same files."""
import json
import os
import shutil
import tempfile
import unittest

import quadevo
from qtest import cli

TINY = """seed = 3
[bp]
individuals = 4
generations = 2
clones = 2
infections = 2
[episode]
seconds = 1.0
"""

# What holds a wall time: generations.csv's last column (and the checkpoint's
# copy of its rows), and these files' keys (the checksum covers them).
WALL_KEYS = {"checkpoint.json": ["wall_seconds", "checksum"], "finished.json": ["wall_seconds"]}


def without_wall(row):
    return row.rsplit(",", 1)[0]


def run_files(run):
    """Every file of a run, relative path -> content less wall times."""
    files = {}
    for root, _, names in os.walk(run):
        for name in names:
            path = os.path.join(root, name)
            rel = os.path.relpath(path, run)
            with open(path, "rb") as f:
                data = f.read()
            if rel == "generations.csv":
                data = [without_wall(row) for row in data.decode().split("\n")]
            elif rel in WALL_KEYS:
                record = json.loads(data)
                for key in WALL_KEYS[rel]:
                    record.pop(key)
                if "rows" in record:
                    record["rows"] = [without_wall(row) for row in record["rows"]]
                data = record
            files[rel] = data
    return files


class EvolveTest(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.mkdtemp(dir=os.environ.get("TMPDIR"))
        self.config = os.path.join(self.tmp, "tiny.toml")
        with open(self.config, "w") as f:
            f.write(TINY)
        self.cli_run = os.path.join(self.tmp, "cli")
        status, _, err = cli("evolve", "--config", self.config, "--out", self.cli_run, "--workers", "2")
        self.assertEqual(status, 0, err)

    def tearDown(self):
        shutil.rmtree(self.tmp)

    def test_a_python_run_is_the_cli_run(self):
        reports = []
        run = os.path.join(self.tmp, "python")
        self.assertEqual(quadevo.evolve(self.config, run, workers=2, progress=reports.append), "finished")
        self.assertEqual(run_files(run), run_files(self.cli_run))
        self.assertEqual([r["generation"] for r in reports], [0, 1, 2])
        self.assertEqual(reports[-1]["best_fitness"], quadevo.Run(run).best_result["fitness"])
        # A Config object is the same run, on one worker too.
        again = os.path.join(self.tmp, "config-object")
        self.assertEqual(quadevo.evolve(quadevo.Config.load(self.config), again, workers=2), "finished")
        self.assertEqual(run_files(again), run_files(self.cli_run))

    def test_stopped_by_its_callback_and_resumed(self):
        run = os.path.join(self.tmp, "stopped")

        def stop_after_first(report):
            if report["generation"] == 1:
                raise RuntimeError("stop here")

        with self.assertRaisesRegex(RuntimeError, "stop here"):
            quadevo.evolve(self.config, run, workers=2, progress=stop_after_first)
        self.assertFalse(quadevo.Run(run).finished)
        self.assertEqual(quadevo.Run(run).checkpoint_generation, 1)
        self.assertEqual(quadevo.resume(run, workers=1), "finished")
        self.assertEqual(run_files(run), run_files(self.cli_run))

    def test_bad_input_raises_before_anything_is_written(self):
        with self.assertRaises(quadevo.InputError):
            quadevo.evolve(self.config, self.cli_run)  # holds a run already
        with self.assertRaises(quadevo.InputError):
            quadevo.resume(os.path.join(self.tmp, "nothing"))
        with self.assertRaises(quadevo.InputError):
            quadevo.evolve(os.path.join(self.tmp, "no-such.toml"), os.path.join(self.tmp, "new"))
        self.assertFalse(os.path.exists(os.path.join(self.tmp, "new")))


if __name__ == "__main__":
    unittest.main()
