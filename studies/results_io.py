"""Reading committed results, for the analysis scripts beside each study.

A run directory (docs/formats.md) holds config.toml, best.json,
generations.csv and, where its first generation started from one,
seed_genome.json; where it was run here, also its phenotype cache
(phenotypes.bin, every episode it simulated). A study directory holds summary.csv, one row a run, and
runs/RUN/ for each. Both are read through the Python package quadevo
(docs/python.md), the C++ readers of the CLI: Run gives its config as a
quadevo.Config (cfg["episode.seconds"]), its best and seed genome as
quadevo.Genome and its generations as quadevo.Run's rows; Study and
read_summary give summary.csv's rows as quadevo.read_summary's dicts (typed:
seed an int, fell a bool, an empty number NaN or None). The package is
imported when a run or summary is first read, so that the record readers
below work without it; without it they raise ResultsError saying to build it
and run with PYTHONPATH=build/python.

A raw record file holds one JSON object a line: the raw.jsonl of
studies/adapt/adapt_compare.py, the validation.jsonl of
scripts/library_from_study.py. It is not a run directory's and is read here.
The committed ones are gzipped (`gzip -n -9`, raw.jsonl.gz), and every
reader here takes either: a path to raw.jsonl reads raw.jsonl.gz where only
that exists, and the reverse. read_csv reads other CSV files, such as
`quadevo simulate --trace` output.

Every reader raises ResultsError naming the file (and the line, for a record)
and what it expected, for the script to print before it exits with status 2;
for a run or summary file that is the package's InputError message, the CLI's.
A script beside a study imports this module with
    sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    import results_io
"""
import csv
import gzip
import io
import json
import os
import zlib
from pathlib import Path


class ResultsError(Exception):
    """A results file that is missing or not what its reader expected."""

    def __init__(self, path, message, text=None):
        super().__init__(text or f"{path}: {message}")
        self.path = str(path)
        self.message = message


def package():
    """The quadevo package (docs/python.md), or ResultsError saying how to get it."""
    try:
        import quadevo
    except ImportError as e:
        raise ResultsError("import quadevo", f"expected the Python package quadevo, got {e}: build it "
                           "(cmake --build build, docs/python.md) and run the script with PYTHONPATH=build/python, "
                           "e.g. PYTHONPATH=build/python /usr/bin/python3 SCRIPT ...") from None
    return quadevo


def package_error(error, path):
    """ResultsError of the package's InputError ERROR about PATH: its message as the CLI prints it
    (which names the file, and the line or field)."""
    text = str(error)
    if text.startswith(str(path)):
        return ResultsError(path, text[len(str(path)):].lstrip(": "), text)
    return ResultsError(path, text)


def through_package(path, read):
    """READ(quadevo), its InputError a ResultsError about PATH."""
    quadevo = package()
    try:
        return read(quadevo)
    except quadevo.InputError as e:
        raise package_error(e, path) from None


# --- files --------------------------------------------------------------------

def read_text(path):
    """The text of PATH, or of PATH.gz (gunzipped) where only that exists."""
    path = existing(path)
    try:
        if path.endswith(".gz"):
            with gzip.open(path, "rt", encoding="utf-8") as f:
                return f.read()
        with open(path, encoding="utf-8") as f:
            return f.read()
    except (OSError, EOFError, zlib.error, UnicodeDecodeError) as e:
        raise ResultsError(path, f"expected a readable text file, got {getattr(e, 'strerror', None) or e}") from None


def read_csv(path, columns=()):
    """PATH's rows as dicts keyed by its header; each of COLUMNS must be in the header. For CSV files
    that are not a run's or a study's (a `quadevo simulate --trace`): those go through Run and read_summary."""
    reader = csv.DictReader(io.StringIO(read_text(path)))
    rows = list(reader)
    for key in columns:
        if key not in (reader.fieldnames or []):
            raise ResultsError(path, f"expected a column {key!r}, got none")
    return rows


def existing(path):
    """PATH if it exists, else its gzipped (or gunzipped) twin if that does; PATH itself (to fail on) otherwise."""
    path = str(path)
    if os.path.exists(path):
        return path
    twin = path[:-3] if path.endswith(".gz") else path + ".gz"
    return twin if os.path.exists(twin) else path


def write_atomic(path, text):
    """Write TEXT to PATH aside (PATH.tmp), then rename it over PATH."""
    path = str(path)
    tmp = path + ".tmp"
    with open(tmp, "w", encoding="utf-8") as f:
        f.write(text)
    os.replace(tmp, path)


# --- raw record files ---------------------------------------------------------

def numbered_records(path):
    """[(line number, object)] of a raw record file (raw.jsonl or raw.jsonl.gz); blank lines are skipped."""
    where = existing(path)
    out = []
    for n, line in enumerate(read_text(where).splitlines(), 1):
        if not line.strip():
            continue
        try:
            out.append((n, json.loads(line)))
        except ValueError as e:
            raise ResultsError(f"{where}:{n}", f"expected one JSON object a line ({e})") from None
    return out


def read_records(path):
    """The objects of a raw record file (raw.jsonl or raw.jsonl.gz), in order."""
    return [rec for _, rec in numbered_records(path)]


def find_records(root, name="raw.jsonl"):
    """Every record file NAME or NAME.gz under ROOT, sorted."""
    found = []
    for folder, _, files in os.walk(root):
        found += [os.path.join(folder, f) for f in files if f in (name, name + ".gz")]
    return sorted(found)


# --- run and study directories, through the package ---------------------------

def read_summary(path):
    """A study's summary.csv, one dict a run (quadevo.read_summary: the columns of `quadevo study summarize`)."""
    path = str(path)
    if not os.path.isfile(path):
        raise ResultsError(path, "expected a study's summary.csv (`quadevo study summarize` writes it), got no such file")
    return through_package(path, lambda quadevo: quadevo.read_summary(path))


class Run:
    """A run directory: config.toml, best.json, generations.csv, seed_genome.json where there is one,
    read by quadevo.Run (once, when first asked)."""

    def __init__(self, path):
        self.path = Path(path)
        self._run = None

    def __str__(self):
        return str(self.path)

    @property
    def name(self):
        return self.path.name

    def has(self, name):
        return (self.path / name).is_file()

    def require(self, *names):
        """Raise ResultsError unless every file of NAMES is in the run directory."""
        for name in names:
            if not self.has(name):
                raise ResultsError(self.path, f"expected a run directory with {name}")
        return self

    def package_run(self):
        """The directory as a quadevo.Run."""
        if self._run is None:
            self._run = through_package(self.path, lambda quadevo: quadevo.Run(self.path))
        return self._run

    def _unreadable(self, name, strict=None):
        """ResultsError for NAME, present but not read: the CLI's error of STRICT(quadevo), the reader
        that refuses it, else what quadevo.Run says of it."""
        path = self.path / name
        if strict is not None:
            through_package(path, strict)  # raises the CLI's message
        said = [m for m in self.package_run().missing if m.startswith(name)]
        return ResultsError(path, f"expected a run's {name} (docs/formats.md), got what quadevo.Run reports: "
                            + (said[0] if said else "nothing read"))

    def config(self):
        """config.toml as a quadevo.Config, read and checked as the CLI reads it (its input files the run's)."""
        config = self.require("config.toml").package_run().config
        if config is None:
            raise self._unreadable("config.toml", lambda quadevo: quadevo.Config.load(self.path / "config.toml"))
        return config

    def config_text(self):
        return self.require("config.toml").package_run().config_text

    def best(self):
        """best.json as a quadevo.Genome."""
        run = self.require("best.json").package_run()
        if run.best is None or run.best_source != "best.json":
            raise self._unreadable("best.json", lambda quadevo: quadevo.Genome.load(self.path / "best.json"))
        return run.best

    def generations(self):
        """generations.csv, one dict a generation (quadevo.Run.generations: generation, best, mean, ...)."""
        run = self.require("generations.csv").package_run()
        if any(m.startswith("generations.csv") and "no complete generation" not in m for m in run.missing):
            raise self._unreadable("generations.csv")
        return run.generations

    def phenotypes(self):
        """phenotypes.bin, every episode the run simulated, as quadevo.Run.phenotypes' NumPy columns
        (fitness, tilt, remaining, distance, sim_seconds, samples, fell, diverged). A committed run
        keeps no cache; a resume rebuilds it."""
        run = self.require("config.toml").package_run()
        return through_package(self.path / "phenotypes.bin", lambda quadevo: run.phenotypes())

    def seed_genome(self):
        """seed_genome.json as a quadevo.Genome, or None for a run that started from random genomes."""
        if not self.has("seed_genome.json"):
            return None
        path = self.path / "seed_genome.json"
        return through_package(path, lambda quadevo: quadevo.Genome.load(path))


class Study:
    """A study directory: summary.csv (a row a run) and runs/RUN/ for each row."""

    def __init__(self, path):
        self.path = Path(path)

    def __str__(self):
        return str(self.path)

    def summary(self):
        return read_summary(self.path / "summary.csv")

    def run(self, name):
        return Run(self.path / "runs" / name)

    def runs(self, status=None):
        """The runs of summary.csv in its order, only those of STATUS (e.g. "finished") if given."""
        return [self.run(r["run"]) for r in self.summary() if status is None or r["status"] == status]
