#!/usr/bin/env bash
# Outside checks: formats Footing writes, read by tools nobody here wrote.
# Usage: scripts/outside_checks.sh PYTHON FOOTING_BIN
set -euo pipefail
py=$1
bin=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
shared=${FOOTING_SHARED:-$(cd "$(dirname "$0")/../.." && pwd)/shared}

check() { # project bench
  out=$("$bin" export "$1" --format mot --bench "$2" -o "$work/$2" --quiet)
  echo "footing: $out"
  tracks=$(sed -E 's/exported ([0-9]+) tracks, ([0-9]+) boxes.*/\1/' <<<"$out")
  boxes=$(sed -E 's/exported ([0-9]+) tracks, ([0-9]+) boxes.*/\2/' <<<"$out")
  "$py" "$(dirname "$0")/trackeval_check.py" "$work/$2" "$2" "$boxes" "$tracks"
}

"$bin" generate -o "$work/gen.footing.json" --sequences 3 --frames 1500 --persons 6 --seed 7 --quiet
check "$work/gen.footing.json" GEN
"$bin" import "$shared/reference/TUD-Campus/gt.txt" -o "$work/tud.footing.json" --quiet
check "$work/tud.footing.json" TUD
echo "outside checks passed"
