#!/usr/bin/env python3
"""Refresh the generated tables that pages under docs/ show inline.

A page marks one with
    <!-- generated: PATH -->
    ...the table...
    <!-- end generated -->
(PATH relative to the repository root). This script replaces the text between
the markers with PATH's table: its lines from the first that starts with '|'
to the last. PATH#HEADING takes only the part of PATH under the markdown
heading HEADING (up to the next heading), for a file with several tables.
The test Docs.InlineGeneratedTablesEqualTheirFiles checks that every such
table equals its file, so no inline table is typed.
"""
import os
import re
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
MARK = re.compile(r"(<!-- generated: (?P<path>[^\n]+?) -->\n)(?P<body>.*?)(<!-- end generated -->)", re.S)


def table_of(spec):
    path, _, heading = spec.partition("#")
    try:
        text = open(os.path.join(ROOT, path)).read()
    except OSError as e:
        sys.stderr.write(f"inline_tables.py: {path}: expected a generated table, got {e.strerror}\n")
        sys.exit(2)
    if heading:
        at = re.search(r"^#+ " + re.escape(heading) + r"\n", text, re.M)
        if not at:
            sys.stderr.write(f"inline_tables.py: {path}: expected a heading '{heading}', got none\n")
            sys.exit(2)
        text = text[at.end() - 1:]
        after = re.search(r"^#", text, re.M)
        if after:
            text = text[:after.start()]
    start, end = text.find("\n|"), text.rfind("|")
    if start < 0:
        sys.stderr.write(f"inline_tables.py: {path}: expected a markdown table, got none\n")
        sys.exit(2)
    return text[start + 1:end + 1] + "\n"


changed = 0
for folder, _, files in os.walk(os.path.join(ROOT, "docs")):
    for name in files:
        if not name.endswith(".md"):
            continue
        page = os.path.join(folder, name)
        text = open(page).read()
        new = MARK.sub(lambda m: m.group(1) + table_of(m.group("path")) + m.group(4), text)
        if new != text:
            tmp = page + ".tmp." + str(os.getpid())
            open(tmp, "w").write(new)
            os.replace(tmp, page)
            changed += 1
            print(os.path.relpath(page, ROOT))
print(f"{changed} page(s) refreshed")
