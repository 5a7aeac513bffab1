#!/usr/bin/env python3
"""The Python side of the pre-fill benchmark: the same work as `footing bench --prefill` on the
same frames — decode each PNG, YOLOX-nano letterbox + RetinaFace input, both sessions, decoding,
NMS — with onnxruntime, numpy and pillow, in one thread as a Python pipeline usually is.
The pre/post-processing is scripts/detector_golden.py's (the golden reference), so both sides
compute the same boxes.

  python scripts/bench/bench_prefill.py --models ../shared/models FRAMES_DIR [--frames 200] [--threads 2]
"""

import argparse
import json
import sys
import time
from pathlib import Path

import numpy as np
import onnxruntime as ort

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))
import detector_golden as g  # noqa: E402


def session(path: Path, threads: int) -> ort.InferenceSession:
    opts = ort.SessionOptions()
    opts.intra_op_num_threads = threads
    opts.inter_op_num_threads = 1
    return ort.InferenceSession(str(path), opts, providers=["CPUExecutionProvider"])


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--models", type=Path, required=True)
    ap.add_argument("--frames", type=int, default=200)
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--repeats", type=int, default=1)
    ap.add_argument("folder", type=Path)
    a = ap.parse_args()
    files = sorted(p for p in a.folder.iterdir() if p.suffix.lower() in (".png", ".jpg", ".jpeg"))[: a.frames]
    yolox = session(a.models / "yolox_nano.onnx", a.threads)
    retina = session(a.models / "retinaface_mnet025.onnx", a.threads)
    g.run_yolox(yolox, g.load_rgb(files[0]), None)  # warm-up
    priors = {}  # per image size, computed once as any real pipeline would
    best = None
    for _ in range(a.repeats):
        in_run = 0.0
        boxes = 0
        t0 = time.perf_counter()
        for f in files:
            rgb = g.load_rgb(f)
            x, r, _, _ = g.yolox_letterbox(rgb)
            t = time.perf_counter()
            raw = yolox.run(["output"], {"images": x})[0][0]
            in_run += time.perf_counter() - t
            cxcywh, score = g.yolox_decode(raw)
            cand = np.nonzero(score > g.YOLOX_SCORE_THRESHOLD)[0]
            bx = np.stack([(cxcywh[cand, 0] - cxcywh[cand, 2] / 2) / r, (cxcywh[cand, 1] - cxcywh[cand, 3] / 2) / r,
                           (cxcywh[cand, 0] + cxcywh[cand, 2] / 2) / r, (cxcywh[cand, 1] + cxcywh[cand, 3] / 2) / r], axis=1)
            boxes += len(g.nms(bx, score[cand], g.YOLOX_NMS_IOU))
            h, w = rgb.shape[:2]
            xr = g.retinaface_input(rgb)
            t = time.perf_counter()
            loc, conf, landm = (o[0].astype(np.float64) for o in retina.run(["loc", "conf", "landmarks"], {"input": xr}))
            in_run += time.perf_counter() - t
            pri = priors.get((h, w))
            if pri is None:
                pri = priors[(h, w)] = g.retinaface_priors(h, w)
            cxcy = pri[:, 0:2] + loc[:, 0:2] * 0.1 * pri[:, 2:4]
            wh = pri[:, 2:4] * np.exp(loc[:, 2:4] * 0.2)
            fb = np.concatenate([cxcy - wh / 2, cxcy + wh / 2], axis=1) * np.array([w, h, w, h], dtype=np.float64)
            sc = conf[:, 1]
            c2 = np.nonzero(sc > g.RETINA_SCORE_THRESHOLD)[0]
            boxes += len(g.nms(fb[c2], sc[c2], g.RETINA_NMS_IOU))
        wall = time.perf_counter() - t0
        if best is None or wall < best[0]:
            best = (wall, in_run, boxes)
    wall, in_run, boxes = best
    print(json.dumps({"frames": len(files), "threads": a.threads, "wall_s": wall, "fps": len(files) / wall,
                      "in_run_share": in_run / wall, "boxes": boxes, "onnxruntime": ort.__version__}))


if __name__ == "__main__":
    main()
