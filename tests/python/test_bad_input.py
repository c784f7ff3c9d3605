"""The bad-input corpus (tests/data/bad) from Python: every file raises
quadevo.InputError, a ValueError, with the CLI's message for the same file;
none crashes the interpreter. Genomes through Genome.load (the CLI: simulate
FILE), configs through Config.load (config --config FILE), study files
through Study.from_file (study FILE --out DIR), robots and terrains through
simulate (simulate --robot FILE, --terrain SPEC)."""
import os
import shutil
import tempfile
import unittest

import quadevo
from qtest import BAD, cli_error

GOOD_GENOME = os.path.join(BAD, "fixtures", "good_genome.json")
SCRATCH = tempfile.mkdtemp(dir=os.environ.get("TMPDIR"))  # where `quadevo study` must begin nothing


def corpus(kind):
    with open(os.path.join(BAD, "manifest.tsv")) as f:
        for line in f:
            if line.startswith("#") or not line.strip():
                continue
            path, expected = line.rstrip("\n").split("\t")
            if path.startswith(kind + "/"):
                yield os.path.join(BAD, path), expected


def read_text(path):
    with open(path, "rb") as f:
        return f.read().decode("utf-8", errors="surrogateescape")


# kind -> (what Python calls, the CLI's arguments for the same input)
KINDS = {
    "genome": (lambda p: quadevo.Genome.load(p), lambda p: ["simulate", p]),
    "config": (lambda p: quadevo.Config.load(p), lambda p: ["config", "--config", p]),
    "robot": (lambda p: quadevo.simulate(GOOD_GENOME, robot=p, seconds=0.1), lambda p: ["simulate", GOOD_GENOME, "--robot", p, "--seconds", "0.1"]),
    "study": (lambda p: quadevo.Study.from_file(p), lambda p: ["study", p, "--out", os.path.join(SCRATCH, "study")]),
    "terrain": (lambda p: quadevo.simulate(GOOD_GENOME, terrain=read_text(p), seconds=0.1),
                lambda p: ["simulate", GOOD_GENOME, "--terrain", read_text(p), "--seconds", "0.1"]),
}


class BadInputTest(unittest.TestCase):
    def test_every_bad_file_raises_the_cli_message(self):
        for kind, (call, cli_args) in KINDS.items():
            cases = list(corpus(kind))
            self.assertGreater(len(cases), 5, kind)
            for path, expected in cases:
                with self.subTest(path):
                    with self.assertRaises(quadevo.InputError) as e:
                        call(path)
                    message = str(e.exception)
                    self.assertIsInstance(e.exception, ValueError)
                    self.assertIn(expected, message)
                    if kind != "terrain":
                        self.assertIn(path, message)
                    self.assertEqual(message, cli_error(*cli_args(path)))

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(SCRATCH)

    def test_the_fuzzers_crash_inputs_load_or_raise_input_error(self):
        # tests/data/fuzz: inputs that once crashed a reader; each must now read or be an InputError.
        fuzz = os.path.join(os.path.dirname(BAD), "fuzz", "robot")
        names = sorted(os.listdir(fuzz))
        self.assertTrue(names)
        for name in names:
            with self.subTest(name):
                try:
                    quadevo.simulate(GOOD_GENOME, robot=os.path.join(fuzz, name), seconds=0.1)
                except quadevo.InputError:
                    pass

    def test_controls_are_accepted(self):
        quadevo.Genome.load(GOOD_GENOME)
        quadevo.Config.load(os.path.join(BAD, "fixtures", "tiny_run.toml"))


if __name__ == "__main__":
    unittest.main()
