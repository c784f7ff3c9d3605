"""quadevo from Python (docs/python.md): genomes, networks, episodes, configs,
run and study directories, through the same C++ as the quadevo CLI."""
from ._quadevo import (Config, Genome, InputError, Network, OutputError, Run, Study, __version__, evolve,
                       open_loop, presets, read_summary, resume, simulate)

__all__ = ["Config", "Genome", "InputError", "Network", "OutputError", "Run", "Study", "__version__", "evolve",
           "generations_frame", "open_loop", "presets", "read_summary", "resume", "simulate", "summary_frame"]


def _frame(rows):
    import pandas  # only when asked for: the package needs no pandas otherwise
    return pandas.DataFrame(rows)


def generations_frame(run):
    """A run's generations.csv as a pandas DataFrame (needs pandas); `run` is a Run or its directory."""
    if not isinstance(run, Run):
        run = Run(run)
    return _frame(run.generations)


def summary_frame(study):
    """A study's summary.csv as a pandas DataFrame (needs pandas); `study` is a Study or its directory."""
    if not isinstance(study, Study):
        study = Study(study)
    return _frame(study.summary())
