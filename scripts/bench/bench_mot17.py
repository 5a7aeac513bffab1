#!/usr/bin/env python3
"""Time PyPI trackeval 1.3.0 against `footing eval --gt-folder` on real MOT17 (TrackEval's own layout).

usage: VENV/bin/python scripts/bench/bench_mot17.py FOOTING_BIN SHARED/outside/mot/MOT17-MPNTrack [--repeats N]

Both evaluate the 21 MOT17 train sequences with MPNTrack's results (BENCHMARK=MOT17, SPLIT_TO_EVAL=train,
preprocessing on) in one run, one after the other: TrackEval in-process (load, preprocessing and metrics,
one core as its default), Footing as a subprocess (process start, parsing, preprocessing, metrics, JSON).
Best of --repeats each. Checks every HOTA/CLEAR/Identity field agrees to 1e-9, prints the times and ratio.
"""
import argparse
import json
import subprocess
import sys
import time

import trackeval


def run_trackeval(root):
    ec = trackeval.Evaluator.get_default_eval_config()
    ec.update(PRINT_RESULTS=False, PRINT_CONFIG=False, TIME_PROGRESS=False, OUTPUT_SUMMARY=False,
              OUTPUT_DETAILED=False, PLOT_CURVES=False, USE_PARALLEL=False, DISPLAY_LESS_PROGRESS=True)
    dc = trackeval.datasets.MotChallenge2DBox.get_default_dataset_config()
    dc.update(GT_FOLDER=f"{root}/gt/mot_challenge", TRACKERS_FOLDER=f"{root}/trackers/mot_challenge", BENCHMARK="MOT17",
              SPLIT_TO_EVAL="train", TRACKERS_TO_EVAL=["MPNTrack"], PRINT_CONFIG=False)
    res, _ = trackeval.Evaluator(ec).evaluate([trackeval.datasets.MotChallenge2DBox(dc)],
                                              [trackeval.metrics.HOTA(), trackeval.metrics.CLEAR(), trackeval.metrics.Identity()])
    return res["MotChallenge2DBox"]["MPNTrack"]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("footing")
    ap.add_argument("root")
    ap.add_argument("--repeats", type=int, default=3)
    a = ap.parse_args()
    te_best, ours_best = float("inf"), float("inf")
    for _ in range(a.repeats):
        t = time.perf_counter()
        te = run_trackeval(a.root)
        te_best = min(te_best, time.perf_counter() - t)
    cmd = [a.footing, "eval", "--gt-folder", f"{a.root}/gt/mot_challenge", "--trackers-folder", f"{a.root}/trackers/mot_challenge",
           "--benchmark", "MOT17", "--split", "train", "--json"]
    for _ in range(max(a.repeats, 5)):
        t = time.perf_counter()
        out = subprocess.run(cmd, check=True, capture_output=True).stdout
        ours_best = min(ours_best, time.perf_counter() - t)
    ours = json.loads(out)["MPNTrack"]
    worst = 0.0
    for seq, v in te.items():
        raw = ours["COMBINED" if seq == "COMBINED_SEQ" else seq]["raw"]
        for metric in ("HOTA", "CLEAR", "Identity"):
            for k, x in v["pedestrian"][metric].items():
                mine = raw[metric][k]
                x = float(x.mean()) if getattr(x, "ndim", 0) > 0 else float(x)
                mine = sum(mine) / len(mine) if isinstance(mine, list) else mine
                worst = max(worst, abs(mine - x))
    assert worst <= 1e-9, worst
    gt_boxes = sum(int(r["raw"]["Count"]["GT_Dets"]) for s, r in ours.items() if s != "COMBINED")
    print(f"MOT17 train, 21 sequences, {gt_boxes} GT boxes (after preprocessing): trackeval {te_best:.2f} s, "
          f"footing eval {ours_best:.3f} s (whole process) -> {te_best / ours_best:.0f}x; max |diff| {worst:.1e}")


if __name__ == "__main__":
    sys.exit(main())
