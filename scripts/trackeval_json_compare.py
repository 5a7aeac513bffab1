#!/usr/bin/env python3
"""Compare `footing eval --gt-folder … --json` with TrackEval's own numbers (trackeval_run.py's JSON).

usage: trackeval_json_compare.py FOOTING.json TRACKER TRACKEVAL.json
Every HOTA/CLEAR/Identity field of every sequence and COMBINED must agree to 1e-9 (HOTA arrays as
their mean over the 19 alphas, as trackeval_run.py writes them: numpy's, so that equal arrays give
equal means to the last bit).
"""
import json
import sys

import numpy

ours_all, tracker, theirs_path = json.load(open(sys.argv[1])), sys.argv[2], sys.argv[3]
ours = ours_all[tracker]
theirs = json.load(open(theirs_path))
worst, fields = 0.0, 0
for seq, want in theirs.items():
    raw = ours["COMBINED" if seq == "COMBINED_SEQ" else seq]["raw"]
    flat = {}
    for metric in ("HOTA", "CLEAR", "Identity"):
        for k, v in raw[metric].items():
            flat[k] = float(numpy.mean(v)) if isinstance(v, list) else v
    for k, v in want.items():
        assert k in flat, f"{seq}: footing has no field {k}"
        d = abs(flat[k] - v)
        assert d <= 1e-9, f"{seq} {k}: footing {flat[k]!r}, TrackEval {v!r}"
        worst, fields = max(worst, d), fields + 1
print(f"outside: footing eval equals TrackEval 1.3.0 on {tracker} ({len(theirs) - 1} sequences + COMBINED, {fields} fields, max |diff| {worst:.1e})")
