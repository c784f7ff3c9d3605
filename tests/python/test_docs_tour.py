"""docs/python.md's tour runs: its ```python blocks, in order, in one namespace,
from a scratch directory that sees the checkout's docs/ and tests/ (so that
runs/ and fitness.png are written there, not into the checkout)."""
import os
import re
import shutil
import tempfile
import unittest

from qtest import SOURCE


class DocsTourTest(unittest.TestCase):
    def test_the_tour_runs(self):
        with open(os.path.join(SOURCE, "docs", "python.md")) as f:
            blocks = re.findall(r"```python\n(.*?)```", f.read(), re.S)
        self.assertGreaterEqual(len(blocks), 3)
        tmp = tempfile.mkdtemp(dir=os.environ.get("TMPDIR"))
        here = os.getcwd()
        try:
            for name in ("docs", "tests"):
                os.symlink(os.path.join(SOURCE, name), os.path.join(tmp, name))
            os.chdir(tmp)
            namespace = {}
            for i, block in enumerate(blocks):
                with self.subTest(block=i):
                    exec(compile(block, f"docs/python.md block {i + 1}", "exec"), namespace)
            self.assertEqual(namespace["status"], "finished")
            self.assertTrue(os.path.isfile(os.path.join("runs", "from-python", "finished.json")))
        finally:
            os.chdir(here)
            shutil.rmtree(tmp)


if __name__ == "__main__":
    unittest.main()
