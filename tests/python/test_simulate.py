"""quadevo.simulate is `quadevo simulate`: the committed bests replay to their
recorded scores bit for bit, the dict is the CLI's JSON, the trace its CSV."""
import concurrent.futures
import csv
import os
import tempfile
import unittest

import numpy

import quadevo
from qtest import GOLDEN, cli, cli_json

# MuJoCo (paper-flat-s1) and ODE (paper-flat-reduced), both engines.
FIXTURES = ["paper-flat-s1", "paper-flat-reduced"]
# Every golden fixture with a best and its config (tests/data/golden/README.md).
GOLDEN_RUNS = sorted(d for d in os.listdir(GOLDEN)
                     if os.path.isfile(os.path.join(GOLDEN, d, "best.json")) and os.path.isfile(os.path.join(GOLDEN, d, "config.toml")))
RECORDED = ["fitness", "tilt", "remaining", "distance", "fell", "diverged", "samples", "sim_seconds"]


class SimulateTest(unittest.TestCase):
    def test_committed_bests_replay_to_their_recorded_scores(self):
        self.assertTrue(set(FIXTURES) <= set(GOLDEN_RUNS))
        for name in GOLDEN_RUNS:
            with self.subTest(name):
                run = os.path.join(GOLDEN, name)
                best = os.path.join(run, "best.json")
                config = os.path.join(run, "config.toml")
                got = quadevo.simulate(best, config=config)
                recorded = quadevo.Genome.load(best).meta["result"]
                for key in RECORDED:
                    self.assertEqual(got[key], recorded[key], key)  # == on floats: the same bits
                self.assertEqual(got, cli_json("simulate", best, "--config", config))
                # A Genome object and a Config object are the same episode as the files.
                again = quadevo.simulate(quadevo.Genome.load(best, config=config), config=quadevo.Config.load(config))
                self.assertEqual(again, got)

    def test_episodes_in_threads_are_the_same_episodes(self):
        # simulate releases the GIL; ODE and MuJoCo worlds are per episode (sim/ode keeps ODE's
        # data per thread), so episodes in threads at once are each the serial one.
        jobs = [(os.path.join(GOLDEN, name, "best.json"), os.path.join(GOLDEN, name, "config.toml"), seconds)
                for name in FIXTURES for seconds in (2.0, 3.0)]
        serial = [quadevo.simulate(b, config=c, seconds=t) for b, c, t in jobs]
        with concurrent.futures.ThreadPoolExecutor(max_workers=4) as pool:
            threaded = list(pool.map(lambda job: quadevo.simulate(job[0], config=job[1], seconds=job[2]), jobs))
        self.assertEqual(threaded, serial)

    def test_world_flags_are_the_cli_flags(self):
        run = os.path.join(GOLDEN, "paper-flat-reduced")
        best = os.path.join(run, "best.json")
        config = os.path.join(run, "config.toml")
        got = quadevo.simulate(best, config=config, terrain="slope:5", engine="mujoco", seconds=2.0, diagnose=True)
        want = cli_json("simulate", best, "--config", config, "--terrain", "slope:5", "--engine", "mujoco",
                        "--seconds", "2", "--diagnose")
        self.assertEqual(got, want)
        self.assertIn("diagnostics", got)
        self.assertEqual(list(got)[:8], RECORDED)  # the CLI's keys, in its order

    def test_trace_is_the_cli_trace(self):
        run = os.path.join(GOLDEN, "paper-flat-reduced")
        best = os.path.join(run, "best.json")
        config = os.path.join(run, "config.toml")
        got = quadevo.simulate(best, config=config, seconds=1.0, trace=True)
        trace = got.pop("trace")
        with tempfile.TemporaryDirectory() as tmp:
            path = os.path.join(tmp, "trace.csv")
            self.assertEqual(got, cli_json("simulate", best, "--config", config, "--seconds", "1", "--trace", path))
            with open(path) as f:
                rows = list(csv.reader(f))
        header = rows[0]
        values = numpy.array([[float(x) for x in r] for r in rows[1:]])
        self.assertEqual(trace["columns"], header)
        self.assertTrue(numpy.array_equal(trace["data"], values))
        n = got["samples"]
        self.assertEqual(trace["time"].shape, (n,))
        self.assertEqual(trace["contacts"].shape, (n, 4))
        self.assertEqual(trace["joint_targets"].shape, (n, 4, 4))
        self.assertEqual(trace["joint_angles"].shape, (n, 4, 4))
        self.assertEqual(trace["torso_position"].shape, (n, 3))
        column = {c: i for i, c in enumerate(header)}
        self.assertTrue(numpy.array_equal(trace["pitch"], values[:, column["pitch"]]))
        self.assertTrue(numpy.array_equal(trace["torso_position"][:, 2], values[:, column["z"]]))
        self.assertTrue(numpy.array_equal(trace["joint_angles"][:, 1, 2], values[:, column["leg2.knee.angle"]]))
        self.assertTrue(numpy.array_equal(trace["contacts"][:, 3], values[:, column["leg4.contact"]]))

    def test_bad_flags_raise_the_cli_error(self):
        best = os.path.join(GOLDEN, "paper-flat-reduced", "best.json")
        for kwargs, flags in [({"seconds": -1.0}, ["--seconds", "-1"]), ({"engine": "bullet"}, ["--engine", "bullet"]),
                              ({"terrain": "slope:x"}, ["--terrain", "slope:x"])]:
            with self.subTest(flags):
                status, _, err = cli("simulate", best, *flags)
                self.assertEqual(status, 2)
                with self.assertRaises(quadevo.InputError) as e:
                    quadevo.simulate(best, **kwargs)
                self.assertEqual("quadevo: error: " + str(e.exception), err.strip())


if __name__ == "__main__":
    unittest.main()
