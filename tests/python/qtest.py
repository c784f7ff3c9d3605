"""What every Python test shares: the source tree, the CLI they compare the package with."""
import json
import os
import subprocess

SOURCE = os.environ["QUADEVO_SOURCE_DIR"]
BINARY = os.environ["QUADEVO_BINARY"]
GOLDEN = os.path.join(SOURCE, "tests", "data", "golden")
BAD = os.path.join(SOURCE, "tests", "data", "bad")


def cli(*args):
    """Run the CLI; (exit status, stdout, stderr)."""
    p = subprocess.run([BINARY, *args], capture_output=True, timeout=600)
    # Messages may quote a file's bytes that are not UTF-8: decoded as the package decodes them.
    return p.returncode, p.stdout.decode("utf-8", "surrogateescape"), p.stderr.decode("utf-8", "surrogateescape")


def cli_json(*args):
    status, out, err = cli(*args)
    if status != 0:
        raise AssertionError(f"quadevo {' '.join(args)}: status {status}: {err}")
    return json.loads(out)


def cli_error(*args):
    """The InputError message the CLI prints for bad input (status 2)."""
    status, _, err = cli(*args)
    if status != 2:
        raise AssertionError(f"quadevo {' '.join(args)}: expected status 2, got {status}: {err}")
    prefix = "quadevo: error: "
    line = err.strip()
    if not line.startswith(prefix):
        raise AssertionError(f"quadevo {' '.join(args)}: no error message: {err}")
    return line[len(prefix):]
