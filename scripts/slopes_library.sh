#!/bin/bash
# A controller library for the slope courses (issue 13, step 3): the paper
# study's gait that validation chose for flat, rough and 5° ground
# (docs/results/adapt/paper-study/selection.md: rough-s1), plus the slopes
# study's long ODE curriculum gaits for 14° and 20° of one seed; then the
# adaptive controller against each entry alone on courses C (14°) and D (20°),
# terrain seeds 1-10.
#   usage: scripts/slopes_library.sh QUADEVO OUT_DIR [SEED]   (run from the repository root)
set -euo pipefail
quadevo=$1 out=$2 seed=${3:-1}
[ -x "$quadevo" ] || { echo "slopes_library.sh: $quadevo: expected the quadevo binary" >&2; exit 2; }
mkdir -p "$out"
lib="$out/library.json"
tmp="$lib.tmp"
rm -f "$tmp"
for label in flat rough slope:5; do
  "$quadevo" library add "$tmp" docs/results/paper/runs/rough-s1 --label "$label" >/dev/null
done
"$quadevo" library add "$tmp" "docs/results/slopes/runs/ode-long-14-oscillation-s$seed" --label slope:14 >/dev/null
"$quadevo" library add "$tmp" "docs/results/slopes/runs/ode-long-20-oscillation-s$seed" --label slope:20 >/dev/null
mv "$tmp" "$lib"
python3 scripts/adapt_compare.py "$quadevo" "$lib" --seeds 1,2,3,4,5,6,7,8,9,10 --courses C,D --out "$out/test"
