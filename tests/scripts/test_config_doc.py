#!/usr/bin/env python3
"""docs/config.md's default file (its first ```toml block) is what `quadevo
config` prints, byte for byte: a key added to the config's field list must
reach the docs too.
usage: test_config_doc.py QUADEVO SOURCE_DIR"""
import os
import re
import subprocess
import sys

quadevo, root = sys.argv[1], sys.argv[2]
doc = open(os.path.join(root, "docs", "config.md")).read()
block = re.search(r"```toml\n(.*?)```", doc, re.S)
printed = subprocess.run([quadevo, "config"], capture_output=True, text=True, check=True).stdout
if block is None:
    print("FAIL: docs/config.md has no ```toml block")
    sys.exit(1)
if block.group(1) != printed:
    doc_lines, new_lines = block.group(1).splitlines(), printed.splitlines()
    print("FAIL: docs/config.md's default file differs from `quadevo config` (paste its output into the block)")
    print("  only in the docs:", [l for l in doc_lines if l not in new_lines][:5])
    print("  only in `quadevo config`:", [l for l in new_lines if l not in doc_lines][:5])
    sys.exit(1)
