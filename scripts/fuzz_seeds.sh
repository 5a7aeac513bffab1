#!/usr/bin/env bash
# Seed the cargo-fuzz corpora from the project's own test files and exports (never from
# ../shared/outside): the malformed corpus, the sample's exports, and a generated project's.
# Usage: scripts/fuzz_seeds.sh FOOTING_BIN   (then: cd fuzz && cargo fuzz run <target> corpus/<target>)
set -euo pipefail
bin=$1
here=$(cd "$(dirname "$0")" && pwd)
root="$here/.."
c="$root/fuzz/corpus"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$c"/{mot,cvat,project,seqinfo,sidecar,cvat_labels}
"$bin" generate -o "$work/g.footing.json" --sequences 1 --frames 120 --persons 3 --quiet
"$bin" export "$work/g.footing.json" --format mot -o "$work/mot" --quiet
"$bin" export "$work/g.footing.json" --format cvat-video -o "$work/v.xml" --quiet
"$bin" export "$work/g.footing.json" --format cvat-images -o "$work/i.xml" --quiet
cp "$root"/tests/malformed/mot_*.txt "$c/mot/"
find "$work/mot" "$root/sample_data/mot" -name gt.txt | while read -r f; do head -c 20000 "$f" > "$c/mot/$(echo "$f" | md5sum | cut -c1-12).txt"; done
find "$work/mot" "$root/sample_data/mot" -name seqinfo.ini -exec sh -c 'cp "$1" "$2/$(echo "$1" | md5sum | cut -c1-12).ini"' _ {} "$c/seqinfo" \;
for x in "$root"/tests/malformed/xml_*.xml "$work/v.xml" "$work/i.xml"; do
  cp "$x" "$c/cvat/"
  { printf 'body=body,person=face,car=skip\n'; cat "$x"; } > "$c/cvat_labels/$(basename "$x")"
done
for x in "$work/v.xml" "$root/sample_data/cvat/sample.xml"; do
  side="${x%.xml}.footing-extras.json"
  { cat "$x"; printf '\xff'; cat "$side"; } > "$c/sidecar/$(basename "$x").bin"
done
cp "$root"/tests/malformed/project_*.json "$work/g.footing.json" "$c/project/"
echo "seeded $(find "$c" -type f | wc -l) files under $c"
