"""quadevo.Config: presets and files as `quadevo config`, keys by their config
names with the config's own checks."""
import os
import tempfile
import unittest

import quadevo
from qtest import GOLDEN, cli, cli_json


class ConfigTest(unittest.TestCase):
    def test_presets_and_files_are_the_cli_config(self):
        self.assertIn("quick", quadevo.presets())
        for preset in quadevo.presets():
            with self.subTest(preset):
                _, out, _ = cli("config", "--preset", preset)
                self.assertEqual(quadevo.Config.preset(preset).to_toml(), out)
        path = os.path.join(GOLDEN, "paper-flat-s1", "config.toml")
        _, out, _ = cli("config", "--config", path)
        self.assertEqual(quadevo.Config.load(path).to_toml(), out)
        _, out, _ = cli("config")
        self.assertEqual(quadevo.Config().to_toml(), out)

    def test_get_and_set_keys(self):
        cfg = quadevo.Config.preset("quick")
        self.assertEqual(cfg["bp.individuals"], 10)
        cfg["bp.individuals"] = 20
        self.assertEqual(cfg["bp.individuals"], 20)
        self.assertEqual(cfg["seed"], 1)  # a top-level key
        cfg["episode.seconds"] = 2.5
        self.assertEqual(cfg["episode.seconds"], 2.5)
        cfg["episode.engine"] = "mujoco"
        self.assertEqual(cfg["episode.engine"], "mujoco")
        cfg["bp.phenotype_cache"] = False
        self.assertIs(cfg["bp.phenotype_cache"], False)
        cfg["trials.worlds"] = ["nominal", "friction=0.5"]
        self.assertEqual(cfg["trials.worlds"], ["nominal", "friction=0.5"])
        cfg["world.terrain"] = "rough+slope:5"
        self.assertIn("bp.individuals", cfg)
        self.assertEqual(len(cfg.keys()), len(set(cfg.keys())))
        again = quadevo.Config.from_toml(cfg.to_toml())
        self.assertEqual(again.to_toml(), cfg.to_toml())
        with self.assertRaises(KeyError):
            cfg["bp.nothing"]

    def test_bad_values_raise_input_error_and_change_nothing(self):
        cfg = quadevo.Config.preset("quick")
        before = cfg.to_toml()
        cases = [("bp.individuals", 1, "bp.individuals: expected an integer in [2, 100000], got 1"),
                 ("bp.individuals", "20", "bp.individuals"),
                 ("bp.individuals", 2.0, "bp.individuals"),
                 ("bp.individualz", 20, "bp.individualz"),
                 ("cpg.tau", float("nan"), "cpg.tau"),
                 ("episode.engine", "bullet", "episode.engine"),
                 ("world.terrain", "lava", "world.terrain"),
                 ("seed", -1, "seed"),
                 ("seed", 2**70, "seed"),
                 ("bp.individuals", None, "bp.individuals"),
                 ("genome.joints_min", 4, "genome")]  # above joints_max: the cross-field check
        for key, value, expected in cases:
            with self.subTest(key=key, value=value):
                with self.assertRaises(quadevo.InputError) as e:
                    cfg[key] = value
                self.assertTrue(str(e.exception).startswith("quadevo.Config: "), str(e.exception))
                self.assertIn(expected, str(e.exception))
                self.assertEqual(cfg.to_toml(), before)
        with self.assertRaises(quadevo.InputError):
            cfg.update({"bp.individuals": 20, "bp.clones": 0})
        self.assertEqual(cfg["bp.individuals"], 10)  # all or none

    def test_a_changed_config_is_the_cli_with_the_changed_file(self):
        run = os.path.join(GOLDEN, "paper-flat-reduced")
        best = os.path.join(run, "best.json")
        cfg = quadevo.Config.load(os.path.join(run, "config.toml"))
        cfg["episode.seconds"] = 1.0
        cfg["world.terrain"] = "rough"
        got = quadevo.simulate(best, config=cfg)
        with tempfile.TemporaryDirectory() as tmp:
            path = os.path.join(tmp, "changed.toml")
            cfg.save(path)
            self.assertEqual(got, cli_json("simulate", best, "--config", path))
        self.assertEqual(got["samples"], 100)


if __name__ == "__main__":
    unittest.main()
