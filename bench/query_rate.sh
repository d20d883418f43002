#!/bin/sh
# Guard answers per second through `rbhd query` on the realistic mix of bench/guard_mix.cpp: one
# process, the request lines through a pipe, answers to /dev/null; every run and the best of them.
#   bench/query_rate.sh [build dir = build] [runs = 5] [lines = 200000]
# RBHD=path/to/rbhd measures another binary on the same mix (e.g. an older build).
set -e
build=${1:-build}
runs=${2:-5}
lines=${3:-200000}
rbhd=${RBHD:-$build/rbhd}
model=$(dirname "$0")/../examples/models/chapter.json
mix=$(mktemp)
trap 'rm -f "$mix"' EXIT
"$build/rbhd_guard_mix" "$lines" > "$mix"
best=0
i=0
while [ "$i" -lt "$runs" ]; do
  i=$((i + 1))
  start=$(date +%s.%N)
  cat "$mix" | "$rbhd" query "$model" > /dev/null
  end=$(date +%s.%N)
  rate=$(awk -v n="$lines" -v a="$start" -v b="$end" 'BEGIN { printf "%d", n / (b - a) }')
  echo "run $i: $(awk -v a="$start" -v b="$end" 'BEGIN { printf "%.3f", b - a }') s, $rate guards/s"
  [ "$rate" -gt "$best" ] && best=$rate
done
echo "best of $runs: $best guards/s ($lines lines)"
