#!/usr/bin/env bash
# Outside checks: formats Footing writes, read by tools nobody here wrote (TrackEval, Datumaro).
# Usage: scripts/outside_checks.sh PYTHON FOOTING_BIN
set -euo pipefail
py=$1
bin=$2
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
shared=${FOOTING_SHARED:-$(cd "$here/../.." && pwd)/shared}

counts() { # "exported N tracks, M boxes → …" → "N M"
  sed -E 's/exported ([0-9]+) tracks, ([0-9]+) boxes.*/\1 \2/' <<<"$1"
}

trackeval_check() { # project bench
  out=$("$bin" export "$1" --format mot --bench "$2" -o "$work/$2" --quiet)
  echo "footing: $out"
  read -r tracks boxes <<<"$(counts "$out")"
  "$py" "$here/trackeval_check.py" "$work/$2" "$2" "$boxes" "$tracks"
}

datumaro_check() { # project name
  for fmt in cvat-video cvat-images; do
    out=$("$bin" export "$1" --format "$fmt" -o "$work/$2-$fmt.xml" --quiet)
    echo "footing: $out"
    read -r tracks boxes <<<"$(counts "$out")"
    "$py" "$here/datumaro_check.py" cvat "$work/$2-$fmt.xml" "$tracks" "$boxes"
  done
  "$bin" export "$1" --format mot --bench DM -o "$work/$2-mot" --quiet >/dev/null
  for seqdir in "$work/$2-mot"/DM-body/*/; do
    rows=$(wc -l < "$seqdir/gt/gt.txt")
    ids=$(cut -d, -f2 "$seqdir/gt/gt.txt" | sort -u | wc -l)
    "$py" "$here/datumaro_check.py" mot_seq "$seqdir" "$ids" "$rows"
  done
}

"$bin" generate -o "$work/gen.footing.json" --sequences 3 --frames 1500 --persons 6 --seed 7 --quiet
trackeval_check "$work/gen.footing.json" GEN
"$bin" import "$shared/reference/TUD-Campus/gt.txt" -o "$work/tud.footing.json" --quiet
trackeval_check "$work/tud.footing.json" TUD
sample="$here/../sample_data/sample.footing.json"
trackeval_check "$sample" SAMPLE

# Real CVAT files nobody here wrote: each imports with the mapping a user would pass and holds
# the boxes an independent count (scripts/cvat_count.py, Python's own XML parser) finds.
while IFS=$'\t' read -r file args refusal; do
  [[ -z "$file" || "$file" == \#* ]] && continue
  xml="$shared/outside/cvat/$file"
  # shellcheck disable=SC2086
  if [[ -n "$refusal" ]]; then
    if err=$("$bin" import "$xml" -o "$work/cvat.footing.json" $args --quiet 2>&1); then echo "FAIL: $file imported, expected «$refusal»"; exit 1; fi
    grep -q "$refusal" <<<"$err" || { echo "FAIL: $file: $err"; exit 1; }
    echo "outside: $file refused as expected: $refusal"
    continue
  fi
  "$bin" import "$xml" -o "$work/cvat.footing.json" $args --quiet >/dev/null 2>&1
  ours=$("$bin" info "$work/cvat.footing.json" --json | "$py" -c 'import json,sys; d=json.load(sys.stdin); print(json.dumps({"body": sum(s["body_boxes"] for s in d), "face": sum(s["face_boxes"] for s in d), "persons": sum(s["persons"] for s in d)}, sort_keys=True))')
  # shellcheck disable=SC2086
  theirs=$("$py" "$here/cvat_count.py" "$xml" $args)
  [[ "$ours" == "$theirs" ]] || { echo "FAIL: $file: footing $ours, independent count $theirs"; exit 1; }
  echo "outside: $file with $args: $ours, as the independent count"
  # CVAT for images: the same images and boxes as Datumaro, the format's reference, reads.
  # shellcheck disable=SC2086
  "$py" "$here/datumaro_cvat_images.py" "$bin" "$xml" $args || exit 1
done < "$here/outside_cvat.tsv"

# MOTChallenge ground truth as TrackEval reads it, and TrackEval's own numbers on MOT17.
out=$("$bin" import "$shared/outside/mot/TUD-seqinfo-minimal/TUD-Stadtmitte" -o "$work/st.footing.json" --quiet 2>/dev/null)
grep -q "10 persons, 1156 boxes" <<<"$out" || { echo "FAIL: TUD-Stadtmitte (MOT15): $out"; exit 1; }
echo "outside: TUD-Stadtmitte (MOT15 columns, seqinfo with name and seqLength only): $out"
mot17="$shared/outside/mot/MOT17-MPNTrack"
"$bin" eval --gt-folder "$mot17/gt/mot_challenge" --trackers-folder "$mot17/trackers/mot_challenge" --benchmark MOT17 --split train --json > "$work/mot17.json"
"$py" "$here/trackeval_json_compare.py" "$work/mot17.json" MPNTrack "$mot17/trackeval_1.3.0_MPNTrack.json"
# And TrackEval itself on the same ground truth against trackers made here (negative and
# fractional ids, IoU exactly 0.5, ties, every class copied): the rules, not one tracker's file.
"$py" "$here/trackeval_mot17_compare.py" "$bin" "$mot17" "$work/mot17-compare" 2>&1 | grep -E "^(trackeval vs|  (MOT|COMBINED|TrackEval|footing)|FAIL)"

# footing eval against TrackEval itself: py-motmetrics' TUD sequences and generated ones.
"$py" "$here/trackeval_compare.py" "$bin" "$work/compare"

if "$py" -c "import datumaro" 2>/dev/null; then
  "$bin" generate -o "$work/gen1.footing.json" --sequences 1 --frames 800 --persons 5 --seed 3 --quiet
  datumaro_check "$work/gen1.footing.json" gen
  datumaro_check "$sample" sample
else
  echo "FAIL: datumaro is not installed in $py"
  exit 1
fi
# The detector golden files, regenerated with Python onnxruntime from PyPI: the committed ones
# (which tests/detect.rs compares our Rust pipeline against) must still be what it computes. The
# sha256 of the tensors made from the image alone must be equal (numpy preprocessing is exact).
# What comes out of a model is float32 from onnxruntime's kernels, which pick their SIMD code per
# CPU: on another machine (an AMD EPYC with AVX2 against the files' machine) boxes moved by a few
# float32 steps (2.6e-5 px at 370 px), so the raw output's sha256 and SFace's input (aligned on
# RetinaFace's landmarks) are not compared, and values agree to 1e-4 — a real change moves more.
"$py" "$here/detector_golden.py" --models "$shared/models" --out "$work/golden" \
  "$shared/testdata/astronaut.png" "$shared/testdata/astronaut_640x480.png" >/dev/null
"$py" - "$here/../tests/golden/detect" "$work/golden" <<'PY'
import json, sys
from pathlib import Path
def walk(a, b, path=""):
    if isinstance(a, dict):
        assert set(a) == set(b), f"{path}: keys differ"
        skip = {"onnxruntime", "raw_output_sha256"} | ({"input_sha256"} if path.endswith(".sface") else set())
        return max([walk(a[k], b[k], f"{path}.{k}") for k in a if k not in skip] or [0.0])
    if isinstance(a, list):
        assert len(a) == len(b), f"{path}: {len(a)} vs {len(b)} items"
        return max([walk(x, y, f"{path}[{i}]") for i, (x, y) in enumerate(zip(a, b))] or [0.0])
    if isinstance(a, float) or isinstance(b, float):
        return abs(a - b)
    assert a == b, f"{path}: {a!r} vs {b!r}"
    return 0.0
worst = 0.0
for f in sorted(Path(sys.argv[1]).glob("golden_*.json")):
    worst = max(worst, walk(json.loads(f.read_text()), json.loads((Path(sys.argv[2]) / f.name).read_text())))
assert worst < 1e-4, f"regenerated golden detections differ by {worst}"
import onnxruntime
print(f"outside: detector golden files regenerated with onnxruntime {onnxruntime.__version__}: same sha256 of every input tensor made from the image, max |diff| {worst:.1e}")
PY

# CenterFace's golden faces, regenerated by deface's own class (PyPI deface 1.5.0): the committed
# ones (tests/detect.rs `centerface_faces_match_deface`) must still be what deface computes.
"$py" "$here/centerface_golden.py" --out "$work/centerface" \
  "$shared/testdata/astronaut.png" "$shared/testdata/astronaut_640x480.png" >/dev/null 2>&1
"$py" - "$here/../tests/golden/detect" "$work/centerface" <<'PY'
import json, sys
from pathlib import Path
worst, n = 0.0, 0
for f in sorted(Path(sys.argv[1]).glob("centerface_*.json")):
    a, b = json.loads(f.read_text()), json.loads((Path(sys.argv[2]) / f.name).read_text())
    assert len(a["faces"]) == len(b["faces"]), f"{f.name}: {len(a['faces'])} vs {len(b['faces'])} faces"
    for x, y in zip(a["faces"], b["faces"]):
        vals = lambda d: d["box"] + [d["score"]] + [v for p in d["landmarks"] for v in p]
        worst = max([worst] + [abs(p - q) for p, q in zip(vals(x), vals(y))])
        n += 1
assert n > 0 and worst < 1e-4, f"regenerated CenterFace faces differ by {worst}"
print(f"outside: CenterFace golden faces regenerated by deface: {n} faces, max |diff| {worst:.1e}")
PY

# The report's HTML page opens in a browser nobody here wrote (Chromium's headless shell, from
# Debian) with no network, and what it renders is not blank: figures and tables drawn.
browser=$(command -v chromium-headless-shell || command -v chromium || true)
if [ -z "$browser" ]; then
  echo "FAIL: no chromium-headless-shell (apt install chromium-headless-shell) for the report check"
  exit 1
fi
"$bin" report "$here/../sample_data/sample.footing.json" -o "$work/report" --quiet >/dev/null
"$browser" --headless --no-sandbox --disable-gpu --hide-scrollbars --window-size=1100,2400 \
  --screenshot="$work/report.png" "file://$work/report/index.html" >/dev/null 2>&1
"$py" - "$work/report.png" <<'PY'
import sys
from PIL import Image
img = Image.open(sys.argv[1]).convert("RGB")
raw = img.tobytes()
px = list(zip(raw[0::3], raw[1::3], raw[2::3]))
white = sum(1 for p in px if min(p) > 245)
coloured = sum(1 for p in px if max(p) - min(p) > 80)
dark = sum(1 for p in px if max(p) < 90)
assert coloured > 20000 and dark > 5000, f"the report rendered blank: {coloured} coloured, {dark} dark of {len(px)} px"
print(f"outside: the report's index.html rendered by {img.size[0]}x{img.size[1]} headless Chromium: {coloured} px of bars, {dark} px of text and rules, {white} white")
PY

# The assignment golden cases, regenerated with PyPI lap: the committed ones (which
# tests/lap_reference.rs reproduces) must be what lap computes.
"$py" "$here/lap_golden.py" "$work/lap.json" >/dev/null
"$py" - "$here/../tests/golden/lap/cases.json" "$work/lap.json" <<'PY'
import json, sys
a, b = (json.load(open(p)) for p in sys.argv[1:3])
assert a["cases"] == b["cases"], "regenerated lap cases differ from tests/golden/lap/cases.json"
print(f"outside: lap {b['lap']} regenerated all {len(b['cases'])} golden assignments identically")
PY

echo "outside checks passed"
