#!/usr/bin/env python3
"""What a search of the controller's settings chose, key by key
(docs/results/adapt-tune/settings.md).

    studies/adapt-tune/settings_table.py TUNE_DIR LIBRARY.json OUT.md

Reads TUNE_DIR/tune.json (the searched space and the starting settings) and
TUNE_DIR/finished.json (the choice), and LIBRARY.json's "controller" object
(the settings a library carries, docs/formats.md#controller-library). Writes
one Markdown table: per searched key its range, the start, the choice, and
the library's value ("removed" when the library has no such key any more).
A missing or malformed file stops the script with status 2, naming it."""
import json
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
from results_io import write_atomic  # noqa: E402


def fail(message):
    sys.stderr.write("settings_table.py: %s\n" % message)
    sys.exit(2)


def load(path, keys):
    try:
        with open(path) as f:
            j = json.load(f)
    except (OSError, ValueError) as e:
        fail("%s: expected a JSON file (%s)" % (path, e))
    for key in keys:
        if key not in j:
            fail("%s: %s: expected that key, got none" % (path, key))
    return j


def value(v):
    if isinstance(v, bool):
        return "on" if v else "off"
    if isinstance(v, float):
        return "%.3g" % v
    return str(v)


def span(s):
    if s["kind"] in ("bool", "handover"):
        return {"bool": "on/off", "handover": "shared, fresh, running"}[s["kind"]]
    text = "%g–%g" % (s["lo"], s["hi"])
    if s["kind"] == "fraction":
        return text + " × the key above"
    if s["kind"] == "optional":
        return "off, or " + text
    return text


def main():
    if len(sys.argv) != 4:
        fail("usage: settings_table.py TUNE_DIR LIBRARY.json OUT.md")
    tune_dir, library, out = sys.argv[1:]
    tune = load(os.path.join(tune_dir, "tune.json"), ("space", "start", "start_settings"))
    finished = load(os.path.join(tune_dir, "finished.json"), ("settings", "why"))
    shipped = load(library, ("controller",))["controller"]
    lines = ["Written by `studies/adapt-tune/settings_table.py` from `%s/tune.json`, `finished.json` and `%s`. "
             "Start: %s. Chosen: %s." % (os.path.basename(os.path.normpath(tune_dir)), library, tune["start"], finished["why"]),
             "",
             "| key | searched | start | chosen | in `%s` |" % library,
             "|---|---|---:|---:|---:|"]
    for s in tune["space"]:
        key = s["key"]
        lines.append("| `%s` | %s | %s | %s | %s |" % (
            key, span(s), value(tune["start_settings"][key]), value(finished["settings"][key]),
            value(shipped[key]) if key in shipped else "removed"))
    write_atomic(out, "\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
