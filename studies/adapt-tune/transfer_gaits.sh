#!/bin/bash
# Issue 40, item 4: do the transfer study's gaits improve the shipped library?
# Each candidate is the shipped library (configs/library/library.json, its
# tuned settings kept) with one transfer best in one slot: replacing the
# flat entry, or added as a rough or slope:5 entry. Each walks the
# validation set's courses C and D (the two the default controller loses;
# validation-CD.toml beside the results), and test_table.py writes the table.
#   usage: studies/adapt-tune/transfer_gaits.sh QUADEVO OUT_DIR [LABEL:RUN ...]
#          (run from the repository root; RUN is a directory under
#          docs/results/transfer/runs/; default: every finished flat, rough
#          and 5 deg best of seeds 1-2, in the slots below)
set -euo pipefail
quadevo=$1 out=$2
shift 2
[ -x "$quadevo" ] || { echo "transfer_gaits.sh: $quadevo: expected the quadevo binary" >&2; exit 2; }
runs=docs/results/transfer/runs
candidates=("$@")
if [ ${#candidates[@]} -eq 0 ]; then
  for r in flat-worst-s1 flat-worst-s2 flat-nominal-s1 flat-nominal-s2 rough-worst-s1 rough-worst-s2 rough-nominal-s1 rough-nominal-s2; do
    candidates+=("flat:$r")
  done
  for r in rough-worst-s1 rough-worst-s2 rough-nominal-s1 rough-mean-s1; do candidates+=("rough:$r"); done
  for r in slope5-worst-s1 slope5-nominal-s1 slope5-scratch-worst-s1; do candidates+=("slope:5:$r"); done
fi
for c in "${candidates[@]}"; do
  [ -f "$runs/${c##*:}/best.json" ] || { echo "transfer_gaits.sh: $runs/${c##*:}/best.json: expected a finished run of the transfer study (candidate $c)" >&2; exit 2; }
done
mkdir -p "$out/libraries"
courses="$out/validation-CD.toml"
# Courses C and D of courses/validation.toml, as they are there.
python3 - courses/validation.toml "$courses.tmp" <<'EOF'
import sys
text = open(sys.argv[1]).read()
parts = text.split("[[course]]")
keep = [p for p in parts[1:] if 'name = "C"' in p or 'name = "D"' in p]
if len(keep) != 2:
    sys.exit("transfer_gaits.sh: %s: expected courses C and D" % sys.argv[1])
open(sys.argv[2], "w").write('# Courses C and D of courses/validation.toml (written by studies/adapt-tune/transfer_gaits.sh).\nset = "validation-CD"\nseconds = 60.0\n' + "".join("[[course]]" + p for p in keep))
EOF
mv "$courses.tmp" "$courses"
results=()
walk() {  # LIB NAME
  "$quadevo" adapt "$1" --courses "$courses" > "$out/$2.json.tmp"
  mv "$out/$2.json.tmp" "$out/$2.json"
  results+=("$out/$2.json")
}
walk configs/library/library.json shipped
for c in "${candidates[@]}"; do
  label=${c%:*} run=${c##*:}
  name="${label//:/}-$run"
  lib="$out/libraries/$name.json"
  cp configs/library/library.json "$lib.tmp"
  "$quadevo" library add "$lib.tmp" "$runs/$run" --label "$label" --replace >/dev/null
  mv "$lib.tmp" "$lib"
  walk "$lib" "$name"
done
python3 "$(dirname "$0")/test_table.py" "$out/screen.md" "${results[@]}"
