#!/usr/bin/env bash
# The installed Python package works on its own: `cmake --install BUILD
# --prefix P`, then, from a directory outside the checkout and with only
# PYTHONPATH=P/SITE (SITE: QUADEVO_PYTHON_INSTALL_DIR, lib/python3.11/dist-packages),
# `import quadevo` finds the installed package (not the build tree's) and its
# episode is the installed CLI's.
# Usage: install_python.sh BUILD_DIR PYTHON SITE
set -euo pipefail
build=$(cd "$1" && pwd)
python=$2
site_dir=$3
work=$(mktemp -d "${TMPDIR:-/tmp}/quadevo_install_python.XXXXXX")
trap 'rm -rf "$work"' EXIT
prefix="$work/prefix"

cmake --install "$build" --prefix "$prefix" >/dev/null
site="$prefix/$site_dir"
for f in "$site/quadevo/__init__.py" "$site"/quadevo/_quadevo*.so; do
  [ -e "$f" ] || { echo "FAIL: not installed: $f"; exit 1; }
done

mkdir -p "$work/elsewhere" && cd "$work/elsewhere"
"$prefix/bin/quadevo" genome random --seed 7 --joints 2 --neurons-per-joint 2 > genome.json
"$prefix/bin/quadevo" simulate genome.json --config "$prefix/share/quadevo/configs/quick.toml" --seconds 0.5 > cli.json
env -u PYTHONPATH PYTHONPATH="$site" PYTHONDONTWRITEBYTECODE=1 "$python" - "$site" "$prefix/share/quadevo/configs/quick.toml" <<'PY'
import json
import os
import sys

import quadevo

site, config = sys.argv[1], sys.argv[2]
where = os.path.realpath(quadevo.__file__)
if not where.startswith(os.path.realpath(site) + os.sep):
    sys.exit(f"FAIL: imported {where}, not the installed package under {site}")
got = quadevo.simulate("genome.json", config=config, seconds=0.5)
with open("cli.json") as f:
    want = json.load(f)
if got != want:
    sys.exit(f"FAIL: the installed package's episode differs from the CLI's:\n{got}\n{want}")
try:
    quadevo.Genome.load("no-such-genome.json")
    sys.exit("FAIL: a missing genome file raised nothing")
except quadevo.InputError as e:
    pass
print(f"imported quadevo {quadevo.__version__} from {where}; its episode is the installed CLI's")
PY
