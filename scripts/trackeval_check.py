#!/usr/bin/env python3
"""Outside check: TrackEval (PyPI trackeval 1.3.0) evaluates Footing's MOT GT export against itself.

Usage: trackeval_check.py GT_FOLDER BENCH EXPECTED_BOXES EXPECTED_TRACKS

GT_FOLDER is what `footing export --format mot --bench BENCH` wrote. The tracker copy keeps the
rows TrackEval scores (class 1, conf != 0) with the class column set to -1, as a tracker file must.
Passes when, over both splits, HOTA == 1, IDSW == 0 and TrackEval counts the same number of GT
boxes and identities that Footing reported.
"""
import os
import shutil
import sys
import tempfile

import trackeval


def main():
    gt_folder, bench, want_boxes, want_tracks = sys.argv[1], sys.argv[2], int(sys.argv[3]), int(sys.argv[4])
    trackers = tempfile.mkdtemp(prefix="footing_te_")
    got_boxes = got_ids = 0
    try:
        for split in ("body", "face"):
            seqmap = os.path.join(gt_folder, "seqmaps", f"{bench}-{split}.txt")
            seqs = [l.strip() for l in open(seqmap)][1:]
            gt_files = [os.path.join(gt_folder, f"{bench}-{split}", s, "gt", "gt.txt") for s in seqs]
            if all(os.path.getsize(f) == 0 for f in gt_files):
                print(f"trackeval {bench}-{split}: no boxes, skipped")
                continue
            data = os.path.join(trackers, f"{bench}-{split}", "copy", "data")
            os.makedirs(data)
            for s in seqs:
                rows = []
                for line in open(os.path.join(gt_folder, f"{bench}-{split}", s, "gt", "gt.txt")):
                    c = line.strip().split(",")
                    if len(c) >= 8 and int(float(c[7])) == 1 and int(float(c[6])) != 0:
                        rows.append(",".join(c[:6] + ["1", "-1", "-1", "-1"]))
                open(os.path.join(data, f"{s}.txt"), "w").write("".join(r + "\n" for r in rows))
            cfg = trackeval.Evaluator.get_default_eval_config()
            cfg.update({"PRINT_RESULTS": False, "PRINT_CONFIG": False, "OUTPUT_SUMMARY": False, "OUTPUT_DETAILED": False,
                        "PLOT_CURVES": False, "LOG_ON_ERROR": None, "USE_PARALLEL": False, "TIME_PROGRESS": False})
            dcfg = trackeval.datasets.MotChallenge2DBox.get_default_dataset_config()
            dcfg.update({"GT_FOLDER": gt_folder, "TRACKERS_FOLDER": trackers, "BENCHMARK": bench, "SPLIT_TO_EVAL": split,
                         "TRACKERS_TO_EVAL": ["copy"], "SEQMAP_FILE": seqmap, "PRINT_CONFIG": False, "OUTPUT_FOLDER": trackers})
            ev = trackeval.Evaluator(cfg)
            res, _ = ev.evaluate([trackeval.datasets.MotChallenge2DBox(dcfg)],
                                 [trackeval.metrics.HOTA(), trackeval.metrics.CLEAR(), trackeval.metrics.Identity()])
            r = res["MotChallenge2DBox"]["copy"]["COMBINED_SEQ"]["pedestrian"]
            hota = float(r["HOTA"]["HOTA"].mean())
            idsw = int(r["CLEAR"]["IDSW"])
            boxes, ids = int(r["Count"]["GT_Dets"]), int(r["Count"]["GT_IDs"])
            print(f"trackeval {bench}-{split}: HOTA {hota:.6f} IDSW {idsw} GT_Dets {boxes} GT_IDs {ids} ({len(seqs)} sequences)")
            if abs(hota - 1.0) > 1e-12 or idsw != 0:
                sys.exit(f"FAIL: {split}: GT against itself must give HOTA 1 and IDSW 0")
            got_boxes += boxes
            got_ids += ids
    finally:
        shutil.rmtree(trackers)
    print(f"trackeval total: {got_boxes} boxes, {got_ids} identities; footing reported {want_boxes} boxes, {want_tracks} tracks")
    if (got_boxes, got_ids) != (want_boxes, want_tracks):
        sys.exit("FAIL: counts differ")


if __name__ == "__main__":
    main()
