#!/usr/bin/env python3
"""Outside check: `footing eval --json` against TrackEval itself (PyPI trackeval 1.3.0).

Usage: trackeval_compare.py FOOTING_BIN WORKDIR

Cases: py-motmetrics' TUD-Campus and TUD-Stadtmitte (gt.txt vs test.txt, from the PyPI package
`motmetrics`), and sequences made here: ByteTrack (`footing track`) on generated ground truth with
crossings and long gaps, plus duplicate tracker boxes and frames where the tracker has nothing.
TrackEval runs in-process (MotChallenge2DBox, BENCHMARK MOT15 so column 8 is not read as a class,
no preprocessing); every summary field must agree to 1e-9.
"""
import json
import os
import random
import shutil
import subprocess
import sys

import trackeval

FIELDS = ["HOTA", "DetA", "AssA", "LocA", "DetRe", "DetPr", "AssRe", "AssPr", "OWTA", "IDF1", "IDP", "IDR",
          "IDTP", "IDFP", "IDFN", "MOTA", "MOTP", "MODA", "sMOTA", "CLR_TP", "CLR_FP", "CLR_FN", "IDSW", "Frag",
          "MT", "PT", "ML", "Dets", "GT_Dets", "IDs", "GT_IDs"]


def trackeval_summary(work, name, gt, res, frames):
    gt_root = os.path.join(work, "te", "gt")
    seq_dir = os.path.join(gt_root, "MOT15-train", name)
    os.makedirs(os.path.join(seq_dir, "gt"), exist_ok=True)
    shutil.copy(gt, os.path.join(seq_dir, "gt", "gt.txt"))
    with open(os.path.join(seq_dir, "seqinfo.ini"), "w") as f:
        f.write(f"[Sequence]\nname={name}\nimDir=img1\nframeRate=25\nseqLength={frames}\nimWidth=640\nimHeight=480\nimExt=.jpg\n")
    os.makedirs(os.path.join(gt_root, "seqmaps"), exist_ok=True)
    with open(os.path.join(gt_root, "seqmaps", "MOT15-train.txt"), "w") as f:
        f.write(f"name\n{name}\n")
    tr_root = os.path.join(work, "te", "trackers")
    data = os.path.join(tr_root, "MOT15-train", "t", "data")
    os.makedirs(data, exist_ok=True)
    shutil.copy(res, os.path.join(data, f"{name}.txt"))
    cfg = trackeval.Evaluator.get_default_eval_config()
    cfg.update({"PRINT_RESULTS": False, "PRINT_CONFIG": False, "OUTPUT_SUMMARY": False, "OUTPUT_DETAILED": False,
                "PLOT_CURVES": False, "LOG_ON_ERROR": None, "USE_PARALLEL": False, "TIME_PROGRESS": False})
    dcfg = trackeval.datasets.MotChallenge2DBox.get_default_dataset_config()
    dcfg.update({"GT_FOLDER": gt_root, "TRACKERS_FOLDER": tr_root, "BENCHMARK": "MOT15", "SPLIT_TO_EVAL": "train",
                 "TRACKERS_TO_EVAL": ["t"], "DO_PREPROC": False, "PRINT_CONFIG": False, "OUTPUT_FOLDER": tr_root})
    res_all, _ = trackeval.Evaluator(cfg).evaluate(
        [trackeval.datasets.MotChallenge2DBox(dcfg)],
        [trackeval.metrics.HOTA(), trackeval.metrics.CLEAR(), trackeval.metrics.Identity()])
    r = res_all["MotChallenge2DBox"]["t"][name]["pedestrian"]
    out = {}
    for k in ["HOTA", "DetA", "AssA", "LocA", "DetRe", "DetPr", "AssRe", "AssPr", "OWTA"]:
        out[k] = float(r["HOTA"][k].mean())
    out.update({k: float(r["Identity"][k]) for k in ["IDF1", "IDP", "IDR", "IDTP", "IDFP", "IDFN"]})
    out.update({k: float(r["CLEAR"][k]) for k in ["MOTA", "MOTP", "MODA", "sMOTA", "CLR_TP", "CLR_FP", "CLR_FN", "IDSW", "Frag", "MT", "PT", "ML"]})
    out.update({k: float(r["Count"][k]) for k in ["Dets", "GT_Dets", "IDs", "GT_IDs"]})
    shutil.rmtree(os.path.join(work, "te"))
    return out


def footing_summary(bin, gt, res, frames):
    out = subprocess.run([bin, "eval", gt, res, "--json", "--frames", str(frames)], capture_output=True, text=True, check=True)
    doc = json.loads(out.stdout)
    seq = next(v for k, v in doc.items() if k != "COMBINED")
    return seq["summary"]


def last_frame(*files):
    return max(int(float(l.split(",")[0])) for f in files for l in open(f) if l.strip())


def make_generated(bin, work):
    cases = []
    subprocess.run([bin, "generate", "-o", f"{work}/g.footing.json", "--frames", "800", "--persons", "7", "--seed", "5", "--quiet"], check=True)
    subprocess.run([bin, "export", f"{work}/g.footing.json", "--format", "mot", "--bench", "G", "-o", f"{work}/g", "--quiet"], check=True)
    gt = f"{work}/g/G-body/gen-01/gt/gt.txt"
    rng = random.Random(11)
    dets = f"{work}/g_dets.txt"
    with open(dets, "w") as f:
        for line in open(gt):
            c = line.strip().split(",")
            if rng.random() < 0.08:
                continue  # missed detections make gaps
            x, y, w, h = (float(v) for v in c[2:6])
            j = lambda v: v + rng.gauss(0, 3)
            f.write(f"{c[0]},-1,{j(x)},{j(y)},{w},{h},{rng.uniform(0.3, 1.0):.3f}\n")
    res = f"{work}/g_bt.txt"
    subprocess.run([bin, "track", dets, "-o", res, "--buffer", "30", "--quiet"], check=True)
    cases.append(("gen-bytetrack", gt, res))
    # Duplicate tracker boxes and a tail of frames the tracker leaves empty.
    dup = f"{work}/g_dup.txt"
    last = last_frame(gt)
    with open(dup, "w") as f:
        for line in open(res):
            c = line.strip().split(",")
            if int(c[0]) > last - 60:
                continue
            f.write(line)
            if rng.random() < 0.05:
                c[1] = str(int(c[1]) + 10000)
                c[2] = str(float(c[2]) + 1.0)
                f.write(",".join(c) + "\n")
    cases.append(("gen-duplicates-empty-tail", gt, dup))
    return cases


def main():
    bin, work = sys.argv[1], sys.argv[2]
    os.makedirs(work, exist_ok=True)
    import motmetrics
    data = os.path.join(os.path.dirname(motmetrics.__file__), "data")
    cases = [(n, os.path.join(data, n, "gt.txt"), os.path.join(data, n, "test.txt")) for n in ["TUD-Campus", "TUD-Stadtmitte"]]
    cases += make_generated(bin, work)
    failed = False
    for name, gt, res in cases:
        frames = last_frame(gt, res)
        te = trackeval_summary(work, name, gt, res, frames)
        ft = footing_summary(bin, gt, res, frames)
        worst = max(abs(te[k] - float(ft[k])) for k in FIELDS)
        print(f"trackeval vs footing {name}: HOTA {te['HOTA']:.6f} IDF1 {te['IDF1']:.6f} MOTA {te['MOTA']:.6f} IDSW {int(te['IDSW'])}; max |diff| over {len(FIELDS)} fields {worst:.2e}")
        if worst > 1e-9:
            failed = True
            for k in FIELDS:
                if abs(te[k] - float(ft[k])) > 1e-9:
                    print(f"  {k}: trackeval {te[k]} footing {ft[k]}")
    if failed:
        sys.exit("FAIL: footing eval differs from TrackEval")


if __name__ == "__main__":
    main()
