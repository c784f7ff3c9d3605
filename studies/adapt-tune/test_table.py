#!/usr/bin/env python3
"""The controllers side by side on one course set (docs/results/adapt-tune).

    studies/adapt-tune/test_table.py OUT.md RESULT.json ...

Each RESULT.json is the output of `quadevo adapt LIB.json --courses SET`
(docs/adaptive.md#course-sets): the adaptive controller, the oracle
(--oracle) or one gait alone (--only LABEL), all on the same set. Writes one
Markdown table, a row per result, a column per course of the set: crossings
of episodes, falls, and the mean distance (m) with its sample standard
deviation. The files must be of the same set (the same courses and episodes),
or the script stops with status 2. Results of different libraries (one entry
swapped, say) may share a table: then each row names its library."""
import json
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
from results_io import write_atomic  # noqa: E402


def fail(message):
    sys.stderr.write("test_table.py: %s\n" % message)
    sys.exit(2)


def load(path):
    try:
        with open(path) as f:
            result = json.load(f)
    except (OSError, ValueError) as e:
        fail("%s: expected the JSON output of quadevo adapt --courses (%s)" % (path, e))
    for key in ("courses", "set", "mode", "summary", "episodes", "library"):
        if key not in result:
            fail("%s: %s: expected the JSON output of quadevo adapt --courses, got no such key" % (path, key))
    return result


def controller(result):
    if result["mode"] == "single":
        return "`%s` alone" % result["only"]
    if result["mode"] == "oracle":
        return "oracle (true ground)"
    if result.get("adapt_config"):
        return "adaptive (`%s`)" % result["adapt_config"]
    settings = result.get("settings", "built-in")
    return "adaptive (%s)" % {"built-in": "built-in defaults", "library": "the library's settings"}.get(settings, settings)


def main():
    if len(sys.argv) < 3:
        fail("usage: test_table.py OUT.md RESULT.json ...")
    out, paths = sys.argv[1], sys.argv[2:]
    results = [load(p) for p in paths]
    first = results[0]
    episodes = [(e["course"], e["seed"]) for e in first["episodes"]]
    for path, r in zip(paths, results):
        if [(e["course"], e["seed"]) for e in r["episodes"]] != episodes or r["set"] != first["set"]:
            fail("%s: episodes: expected the courses and seeds of %s (set %s), got another set" % (path, paths[0], first["set"]))
    one_library = all(r["library"] == first["library"] for r in results)
    courses = [s["course"] for s in first["summary"]]
    lines = ["Written by `studies/adapt-tune/test_table.py` from %s. Set `%s` (`%s`), %s, %g s episodes. "
             "A cell: courses crossed of episodes, falls, mean distance ± sd (m)."
             % (", ".join("`%s`" % os.path.basename(p) for p in paths), first["set"], first["courses"],
                "library `%s`" % first["library"] if one_library else "the library of each row", first["seconds"]),
             "",
             "| controller | " + " | ".join("course %s" % c if c != "all" else "all" for c in courses) + " |",
             "|---|" + "---:|" * len(courses)]
    names = [controller(r) for r in results]
    for path, r in zip(paths, results):
        name = controller(r)
        if not one_library:
            name += ", library `%s`" % r["library"]
        elif names.count(name) > 1:  # two rows of the same controller: the file tells them apart
            name += ", `%s`" % os.path.basename(path)
        cells = ["%d/%d, %d fell, %.2f ± %.2f" % (s["crossed"], s["episodes"], s["fell"], s["mean_distance"], s["sd_distance"])
                 for s in r["summary"]]
        lines.append("| %s | %s |" % (name, " | ".join(cells)))
    write_atomic(out, "\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
