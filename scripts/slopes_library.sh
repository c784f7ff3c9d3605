#!/bin/bash
# A controller library for the slope courses (issue 13, step 3): the paper
# study's gait that validation chose for flat, rough and 5° ground
# (docs/results/adapt/paper-study/selection.md: rough-s1), plus one seed's
# slope gaits from the slopes study; then the adaptive controller against
# each entry alone on courses A-D (scripts/adapt_compare.py).
#   usage: scripts/slopes_library.sh QUADEVO OUT_DIR [SEED [SLOPE14_GROUP SLOPE20_GROUP [FLAG...]]]
#          (run from the repository root)
#   SLOPE14_GROUP, SLOPE20_GROUP: the slopes study's groups whose run of SEED
#     fills slope:14 and slope:20 (default: the long ODE curriculum's
#     ode-long-14-oscillation and ode-long-20-oscillation);
#   FLAG...: `quadevo adapt` flags for every run. With flags, the terrain
#     seeds 11-20 are run too, into OUT_DIR/validation (where the flags were
#     chosen), and the seeds 1-10 into OUT_DIR/test; without, only the test.
set -euo pipefail
quadevo=$1 out=$2 seed=${3:-1} g14=${4:-ode-long-14-oscillation} g20=${5:-ode-long-20-oscillation}
shift $(( $# < 5 ? $# : 5 ))
[ -x "$quadevo" ] || { echo "slopes_library.sh: $quadevo: expected the quadevo binary" >&2; exit 2; }
runs=docs/results/slopes/runs
for g in "$g14" "$g20"; do
  [ -f "$runs/$g-s$seed/best.json" ] || { echo "slopes_library.sh: $runs/$g-s$seed/best.json: expected a finished run of the slopes study" >&2; exit 2; }
done
mkdir -p "$out"
lib="$out/library.json"
tmp="$lib.tmp"
rm -f "$tmp"
for label in flat rough slope:5; do
  "$quadevo" library add "$tmp" docs/results/paper/runs/rough-s1 --label "$label" >/dev/null
done
"$quadevo" library add "$tmp" "$runs/$g14-s$seed" --label slope:14 >/dev/null
"$quadevo" library add "$tmp" "$runs/$g20-s$seed" --label slope:20 >/dev/null
mv "$tmp" "$lib"
args=()
for f in "$@"; do args+=("--adapt-arg=$f"); done
if [ $# -gt 0 ]; then
  python3 scripts/adapt_compare.py "$quadevo" "$lib" --seeds 11,12,13,14,15,16,17,18,19,20 --courses A,B,C,D \
    --out "$out/validation" "${args[@]}"
  python3 scripts/adapt_compare.py "$quadevo" "$lib" --seeds 1,2,3,4,5,6,7,8,9,10 --courses A,B,C,D \
    --out "$out/test" "${args[@]}"
else
  python3 scripts/adapt_compare.py "$quadevo" "$lib" --seeds 1,2,3,4,5,6,7,8,9,10 --courses C,D --out "$out/test"
fi
