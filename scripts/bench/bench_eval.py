#!/usr/bin/env python3
"""Time TrackEval (PyPI trackeval 1.3.0, in-process) against `footing eval` on one long sequence.

Steps (all files under --workdir):
  1. `footing generate` a 1-sequence annotations-only project (default 45,000 frames, 5 persons,
     a keyframe on every frame) and `footing export --format mot --bench FOOTING` it.
     The export folder is directly a TrackEval GT folder:
        export/FOOTING-body/<seq>/gt/gt.txt + seqinfo.ini, export/seqmaps/FOOTING-body.txt
     (BENCHMARK = "FOOTING", SPLIT_TO_EVAL = "body").
  2. Make a deterministic "tracker result" from the body GT (numpy Generator seeded with --seed):
     jitter every box, drop ~5 % of rows, swap two ids from a few frames on, add short false-positive
     tracks; written in MOT results layout to
        trackers/FOOTING-body/perturbed/data/<seq>.txt
  3. Time TrackEval in-process: a fresh Evaluator + MotChallenge2DBox + HOTA/CLEAR/Identity (Count is
     always added by the Evaluator) for that one sequence, load included; best of --te-repeats (3).
  4. Time `footing eval GT RESULTS --json` as a subprocess (wall time: process start, file parsing,
     scoring, JSON printing); best of --ft-repeats (5).
  5. Check that HOTA (mean over the 19 alphas, and each alpha), IDF1, MOTA agree to 1e-9 and IDSW exactly;
     print a table and the speed ratio. --json-out writes everything measured as JSON.

Run with the venv's python (it has trackeval 1.3.0):
    VENV/bin/python scripts/bench/bench_eval.py
"""
import argparse
import contextlib
import io
import json
import os
import os.path as osp
import platform
import shutil
import subprocess
import tempfile
import sys
import time

import numpy as np

BENCH, SPLIT, TRACKER = "FOOTING", "body", "perturbed"


def default_footing():
    for kind in ("release", "debug"):
        p = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "target", kind, "footing")
        if osp.isfile(p) and os.access(p, os.X_OK):
            return p
    return os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "target", "release", "footing")


def run(cmd):
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode != 0:
        raise SystemExit(f"command failed ({r.returncode}): {' '.join(cmd)}\n{r.stderr}")
    return r


def make_gt(footing, work, frames, persons, seed):
    proj = osp.join(work, "bench.footing.json")
    exp = osp.join(work, "export")
    if osp.isdir(exp):
        shutil.rmtree(exp)
    run([footing, "generate", "-q", "-o", proj, "--sequences", "1", "--frames", str(frames),
         "--persons", str(persons), "--key-every", "1", "--seed", str(seed)])
    run([footing, "export", "-q", proj, "--format", "mot", "--bench", BENCH, "-o", exp])
    split_dir = osp.join(exp, f"{BENCH}-{SPLIT}")
    seqs = sorted(d for d in os.listdir(split_dir) if osp.isdir(osp.join(split_dir, d)))
    if len(seqs) != 1:
        raise SystemExit(f"expected one sequence in {split_dir}, got {seqs}")
    return exp, seqs[0]


def perturb(gt_path, out_path, seed, frames, drop=0.05, n_swaps=8, n_fp_tracks=None):
    """Deterministic tracker result derived from the GT (our own perturbation, not TrackEval code)."""
    rng = np.random.default_rng(seed)
    if n_fp_tracks is None:
        n_fp_tracks = max(1, frames // 150)  # 300 short FP tracks (~4k rows) for 45,000 frames
    gt = np.loadtxt(gt_path, delimiter=",", ndmin=2)
    # rows TrackEval scores: class 1 (pedestrian) and col 7 (conf / zero_marked) != 0
    gt = gt[(gt[:, 7] == 1) & (gt[:, 6] != 0)]
    n_gt = len(gt)
    fr = gt[:, 0].astype(np.int64)
    ids = gt[:, 1].astype(np.int64)
    x, y, w, h = (gt[:, k].copy() for k in (2, 3, 4, 5))
    # jitter: centre moves by ~3 % of the size, size scaled by ~4 %
    cx = x + w / 2 + w * rng.normal(0, 0.03, n_gt)
    cy = y + h / 2 + h * rng.normal(0, 0.03, n_gt)
    w = w * np.exp(rng.normal(0, 0.04, n_gt))
    h = h * np.exp(rng.normal(0, 0.04, n_gt))
    x, y = cx - w / 2, cy - h / 2
    # id swaps: from each chosen frame on, two ids present at that frame exchange labels
    swap_frames = np.sort(rng.choice(np.unique(fr), size=n_swaps, replace=False))
    swaps = []
    for f in swap_frames:
        present = np.unique(ids[fr == f])
        if len(present) < 2:
            continue
        a, b = rng.choice(present, size=2, replace=False)
        later = fr >= f
        ia, ib = later & (ids == a), later & (ids == b)
        ids[ia], ids[ib] = b, a
        swaps.append((int(f), int(a), int(b)))
    # drop ~5 % of the rows
    keep = rng.random(n_gt) >= drop
    conf = rng.uniform(0.3, 1.0, n_gt)
    cols = [fr[keep], ids[keep], x[keep], y[keep], w[keep], h[keep], conf[keep]]
    # false positives: short tracks (1..25 frames) of random boxes with ids no GT-derived row uses
    fp_rows = []
    next_id = int(ids.max()) + 1000
    for _ in range(n_fp_tracks):
        length = int(rng.integers(1, 26))
        f0 = int(rng.integers(1, frames - length + 2))
        bw, bh = rng.uniform(20, 80), rng.uniform(50, 200)
        bx, by = rng.uniform(0, 640 - bw), rng.uniform(0, 480 - bh)
        vx, vy = rng.normal(0, 1.5, 2)
        for k in range(length):
            fp_rows.append((f0 + k, next_id, bx + vx * k, by + vy * k, bw, bh, rng.uniform(0.3, 1.0)))
        next_id += 1
    fp = np.array(fp_rows, dtype=np.float64).reshape(-1, 7)
    allr = np.column_stack([np.concatenate([c.astype(np.float64), fp[:, j]]) for j, c in enumerate(cols)])
    allr = allr[np.lexsort((allr[:, 1], allr[:, 0]))]
    os.makedirs(osp.dirname(out_path), exist_ok=True)
    with open(out_path, "w", encoding="utf-8") as f:
        for r in allr:
            f.write(f"{int(r[0])},{int(r[1])},{r[2]:.3f},{r[3]:.3f},{r[4]:.3f},{r[5]:.3f},{r[6]:.4f},-1,-1,-1\n")
    return {"gt_rows": int(n_gt), "result_rows": int(len(allr)), "dropped": int((~keep).sum()),
            "fp_rows": int(len(fp)), "fp_tracks": n_fp_tracks, "swaps": swaps}


def trackeval_once(trackeval, gt_folder, trackers_folder, seqmap, out_folder):
    eval_config = {
        "USE_PARALLEL": False, "BREAK_ON_ERROR": True, "RETURN_ON_ERROR": False,
        "LOG_ON_ERROR": None, "PRINT_RESULTS": False, "PRINT_ONLY_COMBINED": False,
        "PRINT_CONFIG": False, "TIME_PROGRESS": False, "DISPLAY_LESS_PROGRESS": True,
        "OUTPUT_SUMMARY": False, "OUTPUT_EMPTY_CLASSES": False, "OUTPUT_DETAILED": False,
        "PLOT_CURVES": False,
    }
    dataset_config = {
        "GT_FOLDER": gt_folder, "TRACKERS_FOLDER": trackers_folder, "OUTPUT_FOLDER": out_folder,
        "TRACKERS_TO_EVAL": [TRACKER], "CLASSES_TO_EVAL": ["pedestrian"], "BENCHMARK": BENCH,
        "SPLIT_TO_EVAL": SPLIT, "INPUT_AS_ZIP": False, "PRINT_CONFIG": False, "DO_PREPROC": True,
        "TRACKER_SUB_FOLDER": "data", "OUTPUT_SUB_FOLDER": "", "SEQMAP_FILE": seqmap,
        "SKIP_SPLIT_FOL": False,
    }
    sink = io.StringIO()
    t0 = time.perf_counter()
    with contextlib.redirect_stdout(sink):
        evaluator = trackeval.Evaluator(eval_config)
        dataset = trackeval.datasets.MotChallenge2DBox(dataset_config)
        mcfg = {"PRINT_CONFIG": False}
        metrics = [trackeval.metrics.HOTA(mcfg), trackeval.metrics.CLEAR(mcfg), trackeval.metrics.Identity(mcfg)]
        res, msg = evaluator.evaluate([dataset], metrics)
    dt = time.perf_counter() - t0
    status = msg["MotChallenge2DBox"][TRACKER]
    if status != "Success":
        raise SystemExit(f"TrackEval failed: {status}")
    return dt, res["MotChallenge2DBox"][TRACKER]


def trackeval_breakdown(trackeval, gt_folder, trackers_folder, seqmap, out_folder, seq):
    """One extra run through the public dataset/metric methods: load vs preprocess vs each metric."""
    dataset_config = {
        "GT_FOLDER": gt_folder, "TRACKERS_FOLDER": trackers_folder, "OUTPUT_FOLDER": out_folder,
        "TRACKERS_TO_EVAL": [TRACKER], "CLASSES_TO_EVAL": ["pedestrian"], "BENCHMARK": BENCH,
        "SPLIT_TO_EVAL": SPLIT, "PRINT_CONFIG": False, "DO_PREPROC": True, "SEQMAP_FILE": seqmap,
    }
    out = {}
    with contextlib.redirect_stdout(io.StringIO()):
        t0 = time.perf_counter()
        ds = trackeval.datasets.MotChallenge2DBox(dataset_config)
        raw = ds.get_raw_seq_data(TRACKER, seq)
        t1 = time.perf_counter()
        data = ds.get_preprocessed_seq_data(raw, "pedestrian")
        t2 = time.perf_counter()
        out["load_s"], out["preprocess_s"] = t1 - t0, t2 - t1
        mcfg = {"PRINT_CONFIG": False}
        for m in (trackeval.metrics.HOTA(mcfg), trackeval.metrics.CLEAR(mcfg),
                  trackeval.metrics.Identity(mcfg), trackeval.metrics.Count()):
            t = time.perf_counter()
            m.eval_sequence(data)
            out[m.get_name() + "_s"] = time.perf_counter() - t
    return out


def footing_once(footing, gt, res):
    t0 = time.perf_counter()
    r = subprocess.run([footing, "eval", "-q", gt, res, "--json"], capture_output=True, text=True)
    dt = time.perf_counter() - t0
    if r.returncode != 0:
        raise SystemExit(f"footing eval failed ({r.returncode}):\n{r.stderr}")
    return dt, json.loads(r.stdout)


def compare(te_seq, ft_seq):
    """te_seq = TrackEval res[seq]['pedestrian']; ft_seq = footing JSON [seq]['raw']."""
    te_hota = np.asarray(te_seq["HOTA"]["HOTA"], dtype=np.float64)
    ft_hota = np.asarray(ft_seq["HOTA"]["HOTA"], dtype=np.float64)
    rows = [
        ("HOTA (mean of 19 alphas)", float(te_hota.mean()), float(ft_hota.mean()), 1e-9),
        ("HOTA (max |diff| per alpha)", 0.0, float(np.max(np.abs(te_hota - ft_hota))), 1e-9),
        ("IDF1", float(te_seq["Identity"]["IDF1"]), float(ft_seq["Identity"]["IDF1"]), 1e-9),
        ("MOTA", float(te_seq["CLEAR"]["MOTA"]), float(ft_seq["CLEAR"]["MOTA"]), 1e-9),
        ("IDSW", int(te_seq["CLEAR"]["IDSW"]), int(ft_seq["CLEAR"]["IDSW"]), 0),
    ]
    out, ok = [], True
    for name, a, b, tol in rows:
        d = abs(a - b)
        good = d <= tol
        ok &= good
        out.append({"metric": name, "trackeval": a, "footing": b, "abs_diff": d, "tol": tol, "ok": bool(good)})
    # extra information: the largest difference over every field both sides report
    worst = (0.0, None)
    for metric in ("HOTA", "CLEAR", "Identity", "Count"):
        for k, v in te_seq[metric].items():
            fv = ft_seq.get(metric, {}).get(k)
            if fv is None:
                continue
            d = float(np.max(np.abs(np.asarray(v, dtype=np.float64) - np.asarray(fv, dtype=np.float64))))
            if worst[1] is None or d > worst[0]:
                worst = (d, f"{metric}.{k}")
    return ok, out, worst


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--footing", default=default_footing())
    ap.add_argument("--workdir", default=os.path.join(tempfile.gettempdir(), "footing_bench_eval"))
    ap.add_argument("--frames", type=int, default=45000)
    ap.add_argument("--persons", type=int, default=5)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--te-repeats", type=int, default=3)
    ap.add_argument("--ft-repeats", type=int, default=5)
    ap.add_argument("--breakdown", action="store_true", help="one extra TrackEval run timed per stage")
    ap.add_argument("--json-out", default=None)
    args = ap.parse_args()

    import trackeval  # inside main so --help works without it
    os.makedirs(args.workdir, exist_ok=True)
    if not osp.isfile(args.footing):
        raise SystemExit(f"footing binary not found: {args.footing}")
    ft_version = run([args.footing, "--version"]).stdout.strip()

    exp, seq = make_gt(args.footing, args.workdir, args.frames, args.persons, args.seed)
    gt_path = osp.join(exp, f"{BENCH}-{SPLIT}", seq, "gt", "gt.txt")
    trackers = osp.join(args.workdir, "trackers")
    res_path = osp.join(trackers, f"{BENCH}-{SPLIT}", TRACKER, "data", seq + ".txt")
    info = perturb(gt_path, res_path, args.seed, args.frames)
    seqmap = osp.join(exp, "seqmaps", f"{BENCH}-{SPLIT}.txt")
    te_out = osp.join(args.workdir, "te_out")
    print(f"sequence {seq}: {args.frames} frames, {info['gt_rows']} GT body boxes, "
          f"{info['result_rows']} result rows ({info['dropped']} dropped, {info['fp_rows']} FP rows, "
          f"{len(info['swaps'])} id swaps)", flush=True)

    te_times, te_res = [], None
    for i in range(args.te_repeats):
        dt, te_res = trackeval_once(trackeval, exp, trackers, seqmap, te_out)
        te_times.append(dt)
        print(f"  TrackEval run {i + 1}: {dt:.3f} s", flush=True)
    ft_times, ft_res = [], None
    for i in range(args.ft_repeats):
        dt, ft_res = footing_once(args.footing, gt_path, res_path)
        ft_times.append(dt)
        print(f"  footing eval run {i + 1}: {dt:.3f} s", flush=True)
    breakdown = None
    if args.breakdown:
        breakdown = trackeval_breakdown(trackeval, exp, trackers, seqmap, te_out, seq)

    ok, cmp_rows, worst = compare(te_res[seq]["pedestrian"], ft_res[seq]["raw"])
    te_best, ft_best = min(te_times), min(ft_times)
    ratio = te_best / ft_best

    print()
    print(f"{'metric':30s} {'TrackEval':>20s} {'footing':>20s} {'|diff|':>10s}  ok")
    for r in cmp_rows:
        print(f"{r['metric']:30s} {r['trackeval']!r:>20} {r['footing']!r:>20} {r['abs_diff']:10.3g}  {'yes' if r['ok'] else 'NO'}")
    print(f"largest |diff| over all common fields: {worst[0]:.3g} ({worst[1]})")
    print()
    print(f"{'tool':40s} {'best (s)':>9s} {'runs':>5s}  all runs (s)")
    print(f"{'TrackEval 1.3.0 in-process':40s} {te_best:9.3f} {len(te_times):5d}  " + " ".join(f"{t:.3f}" for t in te_times))
    print(f"{'footing eval --json (subprocess, wall)':40s} {ft_best:9.3f} {len(ft_times):5d}  " + " ".join(f"{t:.3f}" for t in ft_times))
    print(f"speed ratio TrackEval / footing = {ratio:.1f}x   (footing: {args.footing})")
    if breakdown:
        print("TrackEval breakdown (one extra run): " + ", ".join(f"{k}={v:.3f}" for k, v in breakdown.items()))
    print("metrics agree" if ok else "METRICS DISAGREE")

    if args.json_out:
        with open(args.json_out, "w", encoding="utf-8") as f:
            json.dump({
                "footing": args.footing, "footing_version": ft_version,
                "trackeval_version": getattr(trackeval, "__version__", "1.3.0 (dist)"),
                "numpy": np.__version__, "python": platform.python_version(),
                "frames": args.frames, "persons": args.persons, "seed": args.seed, "seq": seq,
                "perturbation": info, "trackeval_s": te_times, "footing_s": ft_times,
                "trackeval_best_s": te_best, "footing_best_s": ft_best, "ratio": ratio,
                "agree": ok, "compare": cmp_rows, "largest_diff": worst, "breakdown": breakdown,
            }, f, indent=1)
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
