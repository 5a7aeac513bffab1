#!/usr/bin/env python3
"""Time the official ByteTrack (and BoT-SORT without ReID) `update()` per frame against `footing track`.

Steps (files under --workdir):
  1. `footing generate` + `footing export --format mot` a 1-sequence project (default 45,000 frames,
     5 persons, a keyframe on every frame); take the body GT.
  2. Make detections from it, deterministically (numpy Generator seeded with --seed): jitter every box,
     drop ~8 % of them, draw a score uniformly in [0.1, 1.0); write `frame,-1,x,y,w,h,score,-1,-1,-1`.
  3. Official trackers, each in a fresh worker process of this script (so the global id counter starts at 0
     and the cython_bbox choice is per process). The detections are parsed into per-frame N x 5 arrays
     `[x1, y1, x2, y2, score]` BEFORE timing; then `update()` is called once per frame 1..last (also on empty
     frames, as `footing track` does without --skip-empty) and only the update() calls are timed
     (time.perf_counter around each call, summed). Output lines are built outside the timed part.
       ByteTrack  : ifzhang/ByteTrack yolox/tracker/*.py, BYTETracker(args, frame_rate=25),
                    track_thresh 0.5, match_thresh 0.8, track_buffer 30, mot20 False, img_info = img_size.
       BoT-SORT   : NirAharon/BoT-SORT tracker/{bot_sort,matching,kalman_filter,basetrack,gmc}.py,
                    BoTSORT(args, frame_rate=25), with_reid False, cmc_method 'none', and the defaults of
                    BoT-SORT's tools/track.py (= footing's botsort defaults): track_high 0.6, track_low 0.1,
                    new_track 0.7, match 0.8, proximity 0.5, appearance 0.25, buffer 30.
     Shims: `np.float = float` (removed in numpy 1.24; used by the official files); modules that the
     official files import but never use here are stubbed in sys.modules only if they fail to import:
     `torch` / `torch.nn.functional` (ByteTrack), `fast_reid.fast_reid_interfece` (BoT-SORT), `cv2`,
     `matplotlib.pyplot`. `cython_bbox`: the real PyPI package if importable (--bbox auto/cython), else
     (or with --bbox numpy) our own vectorised numpy stand-in with the same +1-pixel IoU convention.
  4. `footing track DETS -o OUT --tracker bytetrack|botsort --buffer 30 --frame-rate 25` as a subprocess,
     best of --ft-repeats; per-frame time = wall time / frames. That wall time INCLUDES process start,
     reading and parsing the detection file and writing the results file; the Python number does not.
  5. Compare footing's results with the official output (same lines in the same order, ids equal, boxes and
     scores within 1e-6) and print a table with the ratios.

Run with the venv's python:
    VENV/bin/python scripts/bench/bench_track.py
"""
import argparse
import json
import os
import os.path as osp
import platform
import shutil
import subprocess
import tempfile
import sys
import time
import types

import numpy as np

HERE = osp.dirname(osp.abspath(__file__))
# The official files, exported from their repositories (never committed): beside this script, or
# wherever BYTETRACK_PKG / BOTSORT_PKG say.
BT_PKG = os.environ.get("BYTETRACK_PKG", osp.join(HERE, "bytetrack_pkg"))   # yolox/tracker/*.py of ifzhang/ByteTrack
BS_PKG = os.environ.get("BOTSORT_PKG", osp.join(HERE, "botsort_pkg"))       # tracker/*.py of NirAharon/BoT-SORT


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


# ----------------------------------------------------------------------------------------------------
# inputs

def make_dets(footing, work, frames, persons, seed, drop=0.08, emb_dim=0):
    proj = osp.join(work, "track.footing.json")
    exp = osp.join(work, "export")
    if osp.isdir(exp):
        shutil.rmtree(exp)
    run([footing, "generate", "-q", "-o", proj, "--sequences", "1", "--frames", str(frames),
         "--persons", str(persons), "--key-every", "1", "--seed", str(seed)])
    run([footing, "export", "-q", proj, "--format", "mot", "--bench", "FOOTING", "-o", exp])
    split = osp.join(exp, "FOOTING-body")
    seq = sorted(os.listdir(split))[0]
    gt = np.loadtxt(osp.join(split, seq, "gt", "gt.txt"), delimiter=",", ndmin=2)
    rng = np.random.default_rng(seed)
    n = len(gt)
    x, y, w, h = (gt[:, k] for k in (2, 3, 4, 5))
    cx = x + w / 2 + w * rng.normal(0, 0.03, n)
    cy = y + h / 2 + h * rng.normal(0, 0.03, n)
    w = w * np.exp(rng.normal(0, 0.04, n))
    h = h * np.exp(rng.normal(0, 0.04, n))
    score = rng.uniform(0.1, 1.0, n)
    keep = rng.random(n) >= drop
    fr = gt[:, 0].astype(np.int64)
    order = np.lexsort((rng.random(n), fr))  # frame order, random order inside a frame
    dets_path = osp.join(work, "dets.txt")
    lines = [f"{fr[i]},-1,{cx[i] - w[i] / 2:.3f},{cy[i] - h[i] / 2:.3f},{w[i]:.3f},{h[i]:.3f},{score[i]:.4f}" for i in order if keep[i]]
    with open(dets_path, "w", encoding="utf-8") as f:
        f.writelines(l + ",-1,-1,-1\n" for l in lines)
    if emb_dim:
        # Appearance: one random unit direction per person, plus noise per detection (like a ReID
        # model seeing the same person from frame to frame), rounded to the digits written.
        ids = gt[:, 1].astype(np.int64)
        base = {i: rng.normal(0, 1, emb_dim) for i in np.unique(ids)}
        kept = [i for i in order if keep[i]]
        with open(osp.join(work, "dets_emb.txt"), "w", encoding="utf-8") as f:
            for line, i in zip(lines, kept):
                e = base[ids[i]] + rng.normal(0, 0.5, emb_dim)
                e /= np.linalg.norm(e)
                f.write(line + "," + ",".join(f"{v:.5f}" for v in e) + "\n")
    return dets_path, {"gt_rows": int(n), "det_rows": int(keep.sum()), "dropped": int((~keep).sum())}


def load_dets(path, frames):
    """Per-frame N x 5 float64 [x1, y1, x2, y2, score], file order inside a frame, frames 1..last frame in the file
    (what the reference replay and `footing track` do)."""
    per = {}
    last = 0
    with open(path, encoding="utf-8") as f:
        for line in f:
            c = line.strip().split(",")
            if not c[0]:
                continue
            fr = int(float(c[0]))
            x, y, w, h, s = (float(v) for v in c[2:7])
            per.setdefault(fr, []).append((x, y, x + w, y + h, s))
            last = max(last, fr)
    return [np.array(per.get(t, []), dtype=np.float64).reshape(-1, 5) for t in range(1, last + 1)]


# ----------------------------------------------------------------------------------------------------
# worker: the official tracker in this process

def bbox_overlaps_numpy(boxes, query_boxes):
    """Our vectorised stand-in for cython_bbox.bbox_overlaps: IoU with the +1-pixel convention
    (w = x2 - x1 + 1), rows = boxes, cols = query_boxes, 0 where the boxes do not overlap."""
    b = np.asarray(boxes, dtype=np.float64)[:, None, :]
    q = np.asarray(query_boxes, dtype=np.float64)[None, :, :]
    iw = np.minimum(b[..., 2], q[..., 2]) - np.maximum(b[..., 0], q[..., 0]) + 1
    ih = np.minimum(b[..., 3], q[..., 3]) - np.maximum(b[..., 1], q[..., 1]) + 1
    area_b = (b[..., 2] - b[..., 0] + 1) * (b[..., 3] - b[..., 1] + 1)
    area_q = (q[..., 2] - q[..., 0] + 1) * (q[..., 3] - q[..., 1] + 1)
    inter = iw * ih
    ok = (iw > 0) & (ih > 0)
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.where(ok, inter / (area_b + area_q - inter), 0.0)


def install_shims(bbox):
    stubbed = []
    for name, typ in (("float", float), ("int", int), ("bool", bool)):
        if not hasattr(np, name):
            setattr(np, name, typ)
    os.environ.setdefault("MPLBACKEND", "Agg")

    def stub(name, **attrs):
        m = types.ModuleType(name)
        m.__dict__.update(attrs)
        sys.modules[name] = m
        stubbed.append(name)
        return m

    try:
        import torch  # noqa: F401
        import torch.nn.functional  # noqa: F401
    except Exception:
        t = stub("torch")
        t.nn = stub("torch.nn")
        t.nn.functional = stub("torch.nn.functional")
    try:
        import cv2  # noqa: F401
    except Exception:
        stub("cv2")
    try:
        import matplotlib.pyplot  # noqa: F401
    except Exception:
        mpl = stub("matplotlib")
        mpl.pyplot = stub("matplotlib.pyplot")
    try:
        import fast_reid.fast_reid_interfece  # noqa: F401
    except Exception:
        class FastReIDInterface:  # with_reid: hands BoT-SORT the embeddings of the emb file
            def __init__(self, *a, **k):
                self.frame = None  # (N x 5 dets of this frame, N x D embeddings), set before update()

            def inference(self, img, dets):
                boxes, feats = self.frame
                # BoT-SORT asks for the detections above track_high_thresh (0.6), in input order.
                keep = feats[boxes[:, 4] > 0.6]
                assert len(keep) == len(dets)
                return keep
        fr = stub("fast_reid")
        fr.fast_reid_interfece = stub("fast_reid.fast_reid_interfece", FastReIDInterface=FastReIDInterface)
    used = "numpy stand-in"
    if bbox in ("auto", "cython"):
        try:
            import cython_bbox  # noqa: F401
            used = "cython_bbox " + _dist_version("cython_bbox")
        except Exception:
            if bbox == "cython":
                raise
    if used == "numpy stand-in":
        stub("cython_bbox", bbox_overlaps=bbox_overlaps_numpy)
    return stubbed, used


def _dist_version(name):
    try:
        from importlib.metadata import version
        return version(name)
    except Exception:
        return "?"


def worker(kind, dets_path, frames, out_path, bbox, buffer, frame_rate):
    stubbed, bbox_used = install_shims(bbox)
    if kind == "bytetrack":
        sys.path.insert(0, BT_PKG)
        from yolox.tracker.byte_tracker import BYTETracker
        args = types.SimpleNamespace(track_thresh=0.5, match_thresh=0.8, track_buffer=buffer, mot20=False)
        tracker = BYTETracker(args, frame_rate=frame_rate)
        step = lambda dets: tracker.update(dets, (1000, 1000), (1000, 1000))  # noqa: E731  (scale 1)
    else:
        sys.path.insert(0, BS_PKG)
        from tracker.bot_sort import BoTSORT
        args = types.SimpleNamespace(track_high_thresh=0.6, track_low_thresh=0.1, new_track_thresh=0.7,
                                     track_buffer=buffer, match_thresh=0.8, proximity_thresh=0.5,
                                     appearance_thresh=0.25, with_reid=kind == "botsort-reid", cmc_method="none",
                                     name="bench", ablation=False, mot20=False,
                                     fast_reid_config=None, fast_reid_weights=None, device="cpu")
        tracker = BoTSORT(args, frame_rate=frame_rate)
        step = lambda dets: tracker.update(dets, None)  # noqa: E731  (img unused with cmc none, no ReID)

    t0 = time.perf_counter()
    per_frame = load_dets(dets_path, frames)
    feats = load_embeddings(dets_path.replace("dets.txt", "dets_emb.txt"), per_frame) if kind == "botsort-reid" else None
    load_s = time.perf_counter() - t0
    lines = []
    total = 0.0
    pc = time.perf_counter
    for f, dets in enumerate(per_frame, start=1):
        if feats is not None:
            tracker.encoder.frame = (dets, feats[f - 1])
        t = pc()
        out = step(dets)
        total += pc() - t
        for tr in out:
            x, y, w, h = tr.tlwh
            lines.append(f"{f},{tr.track_id},{x},{y},{w},{h},{tr.score},-1,-1,-1\n")
    with open(out_path, "w", encoding="utf-8") as fo:
        fo.writelines(lines)
    import lap
    print(json.dumps({"kind": kind, "frames": len(per_frame), "update_s": total, "load_s": load_s,
                      "lines": len(lines), "bbox": bbox_used, "stubbed": stubbed,
                      "lap": _dist_version("lap"), "numpy": np.__version__,
                      "scipy": _dist_version("scipy"), "lap_file": lap.__file__}))


def load_embeddings(path, per_frame):
    """Per frame, the N x D embeddings of its detections, in the order `load_dets` gives them."""
    a = np.loadtxt(path, delimiter=",", ndmin=2)
    out, at = [], 0
    for dets in per_frame:
        out.append(a[at:at + len(dets), 7:])
        at += len(dets)
    assert at == len(a)
    return out


# ----------------------------------------------------------------------------------------------------
# orchestration

def compare(a_path, b_path, tol=1e-6):
    a = np.loadtxt(a_path, delimiter=",", ndmin=2)
    b = np.loadtxt(b_path, delimiter=",", ndmin=2)
    if a.shape[0] != b.shape[0]:
        return {"same": False, "lines": [int(a.shape[0]), int(b.shape[0])], "why": "line counts differ"}
    if a.shape[0] == 0:
        return {"same": True, "lines": [0, 0]}
    frame_id_equal = bool(np.array_equal(a[:, :2], b[:, :2]))
    d = float(np.max(np.abs(a[:, 2:7] - b[:, 2:7])))
    return {"same": frame_id_equal and d <= tol, "lines": [int(a.shape[0])] * 2,
            "frame_id_equal": frame_id_equal, "max_abs_diff_box_score": d}


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--footing", default=default_footing())
    ap.add_argument("--workdir", default=os.path.join(tempfile.gettempdir(), "footing_bench_track"))
    ap.add_argument("--frames", type=int, default=45000)
    ap.add_argument("--persons", type=int, default=5)
    ap.add_argument("--seed", type=int, default=2)
    ap.add_argument("--buffer", type=int, default=30)
    ap.add_argument("--frame-rate", type=int, default=25)
    ap.add_argument("--trackers", default="bytetrack,botsort",
                    help="comma-separated: bytetrack, botsort (no ReID), botsort-reid (embeddings of --emb-dim)")
    ap.add_argument("--emb-dim", type=int, default=128, help="embedding size for botsort-reid")
    ap.add_argument("--bbox", default="auto", choices=["auto", "cython", "numpy"],
                    help="IoU used by the official code: real cython_bbox if importable (auto), or our numpy stand-in")
    ap.add_argument("--also-numpy-bbox", action="store_true",
                    help="additionally time the official ByteTrack with the numpy stand-in")
    ap.add_argument("--py-repeats", type=int, default=1)
    ap.add_argument("--ft-repeats", type=int, default=3)
    ap.add_argument("--json-out", default=None)
    ap.add_argument("--worker", default=None, help=argparse.SUPPRESS)
    ap.add_argument("--dets", default=None, help=argparse.SUPPRESS)
    ap.add_argument("--out", default=None, help=argparse.SUPPRESS)
    args = ap.parse_args()

    if args.worker:
        worker(args.worker, args.dets, args.frames, args.out, args.bbox, args.buffer, args.frame_rate)
        return 0

    os.makedirs(args.workdir, exist_ok=True)
    if not osp.isfile(args.footing):
        raise SystemExit(f"footing binary not found: {args.footing}")
    ft_version = run([args.footing, "--version"]).stdout.strip()
    reid = "botsort-reid" in args.trackers.split(",")
    dets, info = make_dets(args.footing, args.workdir, args.frames, args.persons, args.seed, emb_dim=args.emb_dim if reid else 0)
    print(f"detections: {info['det_rows']} rows over {args.frames} frames ({info['dropped']} of "
          f"{info['gt_rows']} GT boxes dropped) -> {dets}", flush=True)

    jobs = [(k, args.bbox) for k in args.trackers.split(",")]
    if args.also_numpy_bbox and args.bbox != "numpy":
        jobs.append(("bytetrack", "numpy"))
    results = []
    for kind, bbox in jobs:
        official_out = osp.join(args.workdir, f"official_{kind}_{bbox}.txt")
        py = []
        for i in range(args.py_repeats):
            r = run([sys.executable, osp.abspath(__file__), "--worker", kind, "--dets", dets,
                     "--out", official_out, "--frames", str(args.frames), "--bbox", bbox,
                     "--buffer", str(args.buffer), "--frame-rate", str(args.frame_rate)])
            py.append(json.loads(r.stdout.strip().splitlines()[-1]))
            print(f"  official {kind} ({py[-1]['bbox']}) run {i + 1}: update() total {py[-1]['update_s']:.3f} s", flush=True)
        ft_out = osp.join(args.workdir, f"footing_{kind}.txt")
        ft = []
        for i in range(args.ft_repeats):
            t0 = time.perf_counter()
            extra = ["--reid", "--emb-file", dets.replace("dets.txt", "dets_emb.txt")] if kind == "botsort-reid" else []
            run([args.footing, "track", "-q", dets, "-o", ft_out, "--tracker", kind.replace("-reid", ""),
                 "--buffer", str(args.buffer), "--frame-rate", str(args.frame_rate)] + extra)
            ft.append(time.perf_counter() - t0)
            print(f"  footing track {kind} run {i + 1}: {ft[-1]:.3f} s wall", flush=True)
        nfr = py[0]["frames"]
        py_best = min(p["update_s"] for p in py)
        ft_best = min(ft)
        results.append({
            "tracker": kind, "bbox": py[0]["bbox"], "frames": nfr,
            "official_update_s": [p["update_s"] for p in py], "official_best_s": py_best,
            "official_us_per_frame": py_best / nfr * 1e6, "official_parse_s": py[0]["load_s"],
            "footing_wall_s": ft, "footing_best_s": ft_best, "footing_us_per_frame": ft_best / nfr * 1e6,
            "ratio": py_best / ft_best, "output_check": compare(official_out, ft_out),
            "official_lines": py[0]["lines"], "stubbed": py[0]["stubbed"],
            "versions": {k: py[0][k] for k in ("lap", "numpy", "scipy")},
        })

    print()
    print(f"{'tracker (IoU in official code)':36s} {'official update() s':>19s} {'µs/frame':>9s} "
          f"{'footing wall s':>14s} {'µs/frame':>9s} {'ratio':>7s}  same output")
    for r in results:
        c = r["output_check"]
        print(f"{r['tracker'] + ' (' + r['bbox'] + ')':36s} {r['official_best_s']:19.3f} {r['official_us_per_frame']:9.1f} "
              f"{r['footing_best_s']:14.3f} {r['footing_us_per_frame']:9.1f} {r['ratio']:6.1f}x  "
              f"{'yes' if c['same'] else 'NO'} ({'/'.join(map(str, c['lines']))} lines"
              + (f", max |diff| {c['max_abs_diff_box_score']:.2g}" if 'max_abs_diff_box_score' in c else "") + ")")
    print(f"footing: {args.footing} ({ft_version}); its wall time includes process start, reading "
          f"{info['det_rows']} detection lines and writing the results file; the official number is update() only")

    if args.json_out:
        with open(args.json_out, "w", encoding="utf-8") as f:
            json.dump({"footing": args.footing, "footing_version": ft_version, "python": platform.python_version(),
                       "frames": args.frames, "persons": args.persons, "seed": args.seed, "dets": info,
                       "results": results}, f, indent=1)
    return 0


if __name__ == "__main__":
    sys.exit(main())
