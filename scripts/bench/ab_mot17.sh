#!/usr/bin/env bash
# Interleaved A/B timing of `footing eval` in TrackEval's folder layout on MOT17/MPNTrack: every
# round runs each binary once, so this machine's drift (±30 % within minutes) hits all alike.
# usage: scripts/bench/ab_mot17.sh ROUNDS MOT17_ROOT BIN [BIN ...]   (prints min and median wall, ms)
set -euo pipefail
rounds=$1 root=$2; shift 2
out=$(mktemp -d)
for _ in $(seq "$rounds"); do
  for i in $(seq $#); do
    bin=${!i}
    start=$(date +%s%N)
    "$bin" eval --gt-folder "$root/gt/mot_challenge" --trackers-folder "$root/trackers/mot_challenge" \
      --benchmark MOT17 --split train --json >/dev/null
    echo $(( ($(date +%s%N) - start) / 1000000 )) >>"$out/$i"
  done
done
for i in $(seq $#); do
  sort -n "$out/$i" >"$out/$i.sorted"
  echo "${!i}: min $(head -1 "$out/$i.sorted") ms, median $(sed -n "$((rounds / 2 + 1))p" "$out/$i.sorted") ms"
done
rm -r "$out"
