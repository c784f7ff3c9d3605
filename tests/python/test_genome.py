"""Genomes and networks: load, check and save as the CLI does; the open loop as `quadevo cpg`."""
import csv
import io
import os
import tempfile
import unittest

import numpy

import quadevo
from qtest import GOLDEN, cli

RUN = os.path.join(GOLDEN, "paper-flat-s1")
BEST = os.path.join(RUN, "best.json")


class GenomeTest(unittest.TestCase):
    def test_structure_of_a_committed_best(self):
        g = quadevo.Genome.load(BEST)
        self.assertEqual(g.joints, 3)  # generations.csv: joints 3, "4;3;3", 40 neurons
        self.assertEqual(g.neurons_per_joint, [4, 3, 3])
        self.assertEqual(g.neurons_per_leg, 10)
        self.assertEqual(g.joint_names, ["hip_x", "knee", "hip_y"])
        self.assertEqual(g.meta["generation"], 16)
        net = g.network()
        self.assertEqual(net.joints, 3)
        self.assertEqual(net.neurons, 40)
        self.assertEqual(net.neurons_per_joint, [4, 3, 3])
        self.assertEqual(len(net.neuron_names), 40)
        self.assertEqual(net.synapses, net.motor_synapses + net.sensory_synapses)
        self.assertEqual(net.cost()["neurons"], 40)

    def test_synapse_counts_are_the_cli_check(self):
        _, out, _ = cli("genome", "check", BEST)
        lines = {line.split(":", 1)[0].strip(): line.split(":", 1)[1] for line in out.splitlines()[1:]}
        net = quadevo.Genome.load(BEST).network()
        self.assertIn(f"{net.motor_synapses} in all", lines["motor synapses"])
        self.assertIn(f"{net.sensory_synapses} in all", lines["sensory synapses"])
        self.assertTrue(lines["multiply-adds/step"].strip().startswith(str(net.cost(4)["multiply_adds"])))

    def test_save_and_load_again(self):
        g = quadevo.Genome.load(BEST)
        with tempfile.TemporaryDirectory() as tmp:
            path = os.path.join(tmp, "copy.json")
            g.save(path)
            again = quadevo.Genome.load(path)
        self.assertEqual(again, g)
        self.assertEqual(again.to_text(), g.to_text())
        self.assertEqual(again.meta, g.meta)
        self.assertEqual(quadevo.Genome.from_text(g.to_text()), g)
        with self.assertRaises(quadevo.OutputError) as e:  # an OSError, as the CLI's exit status 3
            g.save(os.path.join(BEST, "cannot", "be.json"))
        self.assertIsInstance(e.exception, OSError)

    def test_a_config_limits_the_genome_as_the_cli(self):
        # quick's search space has at most 2 joints; a preset does not limit a
        # file (as --preset), a config file does (as --config).
        quick = quadevo.Config.preset("quick")
        quadevo.Genome.load(BEST, config=quick)
        with tempfile.TemporaryDirectory() as tmp:
            path = os.path.join(tmp, "quick.toml")
            quick.save(path)
            with self.assertRaises(quadevo.InputError) as e:
                quadevo.Genome.load(BEST, config=path)
            self.assertIn(BEST, str(e.exception))
            self.assertIn("joints", str(e.exception))

    def test_open_loop_is_the_cli_cpg(self):
        config = os.path.join(RUN, "config.toml")
        got = quadevo.open_loop(BEST, seconds=2.0, config=config)
        _, out, _ = cli("cpg", BEST, "--seconds", "2", "--config", config)
        rows = list(csv.reader(io.StringIO(out)))
        header, values = rows[0], numpy.array([[float(x) for x in r] for r in rows[1:]])
        self.assertEqual(got["t"].shape, (201,))
        self.assertEqual(got["y"].shape, (201, 40))
        self.assertEqual(got["theta"].shape, (201, 4, 3))
        self.assertEqual([f"{n}.y" for n in got["neuron_names"]], header[1:41])
        self.assertTrue(numpy.array_equal(got["t"], values[:, 0]))
        self.assertTrue(numpy.array_equal(got["y"], values[:, 1:41]))
        self.assertTrue(numpy.array_equal(got["theta"].reshape(201, 12), values[:, 41:]))
        self.assertGreater(numpy.ptp(got["theta"][100:, 0, 0]), 0.0)  # it oscillates

    def test_open_loop_checks_its_seconds(self):
        with self.assertRaises(quadevo.InputError):
            quadevo.open_loop(BEST, seconds=-1.0)


if __name__ == "__main__":
    unittest.main()
