#!/usr/bin/env bash
# Fuzz every parser for SECONDS each (default 600) with libFuzzer, under
# AddressSanitizer and UBSan (docs/reliability.md#fuzzing):
#   scripts/fuzz.sh [SECONDS] [TARGET...]     targets: genome config robot library terrain checkpoint study
# Builds build-fuzz/ with clang. Seeds come from the committed files
# (configs/, robots/, studies/, docs/results/, tests/data/), copied, never
# changed. Each target's corpus grows in build-fuzz/corpus/TARGET; crashing
# inputs land in build-fuzz/crashes/TARGET: copy them to tests/data/fuzz/TARGET,
# fix the parser, and the ctest fuzz_regressions_TARGET keeps them fixed.
# Each run's final statistics are appended to docs/results/fuzz/runs.tsv and
# docs/results/fuzz/table.md is rewritten (scripts/fuzz_record.py).
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-600}
shift || true
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(genome config robot library terrain checkpoint study)

command -v clang++ >/dev/null || { echo "fuzz.sh: needs clang++ (apt-get install clang libclang-rt-dev)" >&2; exit 2; }
CXX=clang++ CC=clang cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DQUADEVO_FUZZ=ON \
  -DQUADEVO_SANITIZE=address,undefined -DQUADEVO_BUILD_TESTS=OFF -DQUADEVO_BUILD_BENCH=OFF >/dev/null
# The code the targets are built from, as each run's record names it.
built_from="$(git rev-parse --short HEAD)$(git diff --quiet HEAD -- src fuzz || echo +changes)"
nice -n 5 cmake --build build-fuzz -j"$(nproc)" --target "${targets[@]/#/fuzz_}"

seed() {  # seed TARGET FILES...: copy committed files into the target's seed folder
  local dir=build-fuzz/seeds/$1
  shift
  mkdir -p "$dir"
  for f in "$@"; do [ -f "$f" ] && cp "$f" "$dir/$(echo "$f" | tr '/' '_')"; done
}
mapfile -t genomes < <(find docs/results -name best.json -o -name 'gen_000*.json' | head -40)
mapfile -t configs < <(find configs docs/results -name '*.toml' ! -name 'study.toml' | head -40)
mapfile -t checkpoints < <(find docs/results -name checkpoint.json | head -10)
seed genome "${genomes[@]}" tests/data/bad/fixtures/good_genome.json
seed config "${configs[@]}"
seed robot robots/*.toml
seed library tests/data/library/library.json tests/data/bad/fixtures/good_library.json
seed checkpoint "${checkpoints[@]}" tests/data/bad/fixtures/valid_checkpoint.json
seed study studies/*.toml
mkdir -p build-fuzz/seeds/terrain
i=0
for spec in flat rough slope:14 rough+slope:14+friction=0.5 "rough:height=0.03,spacing=0.2,seed=3+slope:-5" \
            "course:flat(3m),rough(3m),slope:14(3m),flat(3m)"; do
  printf '%s' "$spec" > "build-fuzz/seeds/terrain/spec$((i++))"
done

ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1}
UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1}
export ASAN_OPTIONS UBSAN_OPTIONS
status=0
for t in "${targets[@]}"; do
  mkdir -p "build-fuzz/corpus/$t" "build-fuzz/crashes/$t"
  echo "fuzz.sh: $t for $seconds s"
  # -rss_limit_mb: a parser may hold what it reads, not 2 GB of it; -timeout: a hang is a finding.
  # New inputs go to the first folder only; the others (committed) are read.
  mkdir -p "tests/data/fuzz/$t"
  findings=none
  if ! build-fuzz/fuzz_"$t" "build-fuzz/corpus/$t" "build-fuzz/seeds/$t" tests/data/bad/"$t" tests/data/fuzz/"$t" \
       -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=65536 \
       -artifact_prefix="build-fuzz/crashes/$t/" -print_final_stats=1 2> "build-fuzz/$t.log"; then
    echo "fuzz.sh: $t FOUND A PROBLEM: see build-fuzz/$t.log and build-fuzz/crashes/$t/" >&2
    status=1
    findings=found
  fi
  # The run's statistics go to docs/results/fuzz/runs.tsv (docs/reliability.md#fuzzing).
  scripts/fuzz_record.py add "$t" "$seconds" "$findings" "$built_from"
  # Executions, edges covered (cov) and corpus size, as docs/reliability.md#fuzzing gives them.
  grep -E "cov: [0-9]+" "build-fuzz/$t.log" | tail -1 | sed "s/^/  $t: /" || true
done
scripts/fuzz_record.py table
exit $status
