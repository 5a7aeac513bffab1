#!/usr/bin/env python3
"""Golden outputs of Footing's detector pipelines, computed with numpy + onnxruntime + pillow.

For each image this writes one JSON file with:
  * yolox:      YOLOX-nano person boxes (letterbox 416, grid decode, score = obj * cls[person], NMS)
  * retinaface: RetinaFace-mnet0.25 faces (native size, prior-box decode, NMS) with 5 landmarks
  * sface:      the SFace embedding (128-d, L2-normalised) of the best RetinaFace face,
                aligned to the ArcFace 112x112 template with a least-squares similarity transform
  * yunet:      YuNet (2023mar) faces, input zero-padded to a multiple of 32

Every preprocessing step is written out here in plain numpy so that the Rust side can reproduce it
exactly; each stage also records the SHA-256 of its float32 input tensor (C order, little endian),
so a Rust port can check its preprocessing bit for bit before comparing detections. (YOLOX's
`raw_output_sha256` records the model output on the machine that wrote the file: onnxruntime picks its
SIMD kernels per CPU, so on another machine its last bits, and this hash, may differ.)

Usage:
  python scripts/detector_golden.py --models ../shared/models --out DIR IMAGE [IMAGE ...]
"""

from __future__ import annotations

import argparse
import hashlib
import json
import math
from pathlib import Path

import numpy as np
import onnxruntime as ort
from PIL import Image

# ---------------------------------------------------------------- settings

YOLOX_SIZE = 416
YOLOX_STRIDES = (8, 16, 32)
YOLOX_PAD_VALUE = 114.0
YOLOX_SCORE_THRESHOLD = 0.1  # keep score > threshold
YOLOX_NMS_IOU = 0.45  # suppress IoU > threshold
PERSON_CLASS = 0

RETINA_MEAN_BGR = (104.0, 117.0, 123.0)
RETINA_STEPS = (8, 16, 32)
RETINA_MIN_SIZES = ((16, 32), (64, 128), (256, 512))
RETINA_VARIANCES = (0.1, 0.2)
RETINA_SCORE_THRESHOLD = 0.5
RETINA_NMS_IOU = 0.4

YUNET_STRIDES = (8, 16, 32)
YUNET_SCORE_THRESHOLD = 0.5
YUNET_NMS_IOU = 0.3

# ArcFace / SFace 112x112 template: right eye, left eye (as seen in the image: the subject's
# right eye is on the image's left), nose tip, right mouth corner, left mouth corner.
ARCFACE_TEMPLATE = np.array(
    [
        [38.2946, 51.6963],
        [73.5318, 51.5014],
        [56.0252, 71.7366],
        [41.5493, 92.3655],
        [70.7299, 92.2041],
    ],
    dtype=np.float64,
)
SFACE_SIZE = 112


# ---------------------------------------------------------------- helpers


def tensor_sha256(t: np.ndarray) -> str:
    return hashlib.sha256(np.ascontiguousarray(t, dtype="<f4").tobytes()).hexdigest()


def load_rgb(path: Path) -> np.ndarray:
    """HxWx3 uint8, RGB."""
    return np.asarray(Image.open(path).convert("RGB"), dtype=np.uint8)


def hwc_to_nchw(img: np.ndarray) -> np.ndarray:
    return np.ascontiguousarray(img.transpose(2, 0, 1)[None], dtype=np.float32)


def bilinear_sample(img: np.ndarray, sx: np.ndarray, sy: np.ndarray) -> np.ndarray:
    """Sample img (HxWxC, any dtype) at float64 source coordinates (pixel centres at integers).

    Taps outside the image contribute 0 (constant border of zero). For each output pixel:
      x0 = floor(sx), y0 = floor(sy), fx = sx - x0, fy = sy - y0
      top    = (1 - fx) * p(y0, x0)   + fx * p(y0, x0+1)
      bottom = (1 - fx) * p(y0+1, x0) + fx * p(y0+1, x0+1)
      value  = (1 - fy) * top + fy * bottom        (all in float64, then cast to float32)
    """
    h, w = img.shape[:2]
    src = img.astype(np.float64)
    x0 = np.floor(sx)
    y0 = np.floor(sy)
    fx = (sx - x0)[..., None]
    fy = (sy - y0)[..., None]
    x0 = x0.astype(np.int64)
    y0 = y0.astype(np.int64)

    def tap(yy, xx):
        inside = (xx >= 0) & (xx < w) & (yy >= 0) & (yy < h)
        v = src[np.clip(yy, 0, h - 1), np.clip(xx, 0, w - 1)]
        return np.where(inside[..., None], v, 0.0)

    top = (1.0 - fx) * tap(y0, x0) + fx * tap(y0, x0 + 1)
    bottom = (1.0 - fx) * tap(y0 + 1, x0) + fx * tap(y0 + 1, x0 + 1)
    return ((1.0 - fy) * top + fy * bottom).astype(np.float32)


def resize_bilinear(img: np.ndarray, new_w: int, new_h: int) -> np.ndarray:
    """Bilinear resize with half-pixel centres and edge clamping (OpenCV INTER_LINEAR geometry,
    no antialiasing, no intermediate rounding). Returns float32 HxWxC.

      sx = clamp((dx + 0.5) * (w / new_w) - 0.5, 0, w - 1)
      sy = clamp((dy + 0.5) * (h / new_h) - 0.5, 0, h - 1)
    The clamp keeps every tap inside the image (a tap at x0+1 == w has weight 0)."""
    h, w = img.shape[:2]
    dx = np.arange(new_w, dtype=np.float64)
    dy = np.arange(new_h, dtype=np.float64)
    sx = np.clip((dx + 0.5) * (w / new_w) - 0.5, 0.0, w - 1.0)
    sy = np.clip((dy + 0.5) * (h / new_h) - 0.5, 0.0, h - 1.0)
    gx, gy = np.meshgrid(sx, sy)
    # Clamp x0+1 / y0+1 to the last pixel instead of treating it as outside.
    padded = np.concatenate([img, img[:, -1:]], axis=1)
    padded = np.concatenate([padded, padded[-1:]], axis=0)
    return bilinear_sample(padded, gx, gy)


def iou(a: np.ndarray, b: np.ndarray) -> float:
    """Boxes x1,y1,x2,y2 in continuous coordinates (no +1)."""
    iw = max(0.0, min(a[2], b[2]) - max(a[0], b[0]))
    ih = max(0.0, min(a[3], b[3]) - max(a[1], b[1]))
    inter = iw * ih
    union = (a[2] - a[0]) * (a[3] - a[1]) + (b[2] - b[0]) * (b[3] - b[1]) - inter
    return inter / union if union > 0 else 0.0


def nms(boxes: np.ndarray, scores: np.ndarray, iou_threshold: float) -> list[int]:
    """Greedy NMS: visit candidates by score descending (ties: lower index first); keep a
    candidate unless its IoU with an already kept box is > iou_threshold."""
    order = sorted(range(len(scores)), key=lambda i: (-scores[i], i))
    keep: list[int] = []
    for i in order:
        if all(iou(boxes[i], boxes[k]) <= iou_threshold for k in keep):
            keep.append(i)
    return keep


def make_session(path: Path) -> ort.InferenceSession:
    opts = ort.SessionOptions()
    opts.intra_op_num_threads = 1
    opts.inter_op_num_threads = 1
    return ort.InferenceSession(str(path), opts, providers=["CPUExecutionProvider"])


# ---------------------------------------------------------------- YOLOX-nano


def yolox_letterbox(rgb: np.ndarray) -> tuple[np.ndarray, float, int, int]:
    h, w = rgb.shape[:2]
    m = max(h, w)
    new_w, new_h = (w * YOLOX_SIZE) // m, (h * YOLOX_SIZE) // m  # == floor(w*r), floor(h*r)
    r = YOLOX_SIZE / m  # == min(416/h, 416/w)
    canvas = np.full((YOLOX_SIZE, YOLOX_SIZE, 3), YOLOX_PAD_VALUE, dtype=np.float32)
    canvas[:new_h, :new_w] = resize_bilinear(rgb, new_w, new_h)
    bgr = canvas[:, :, ::-1]
    return hwc_to_nchw(bgr), r, new_w, new_h


def yolox_decode(raw: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """raw: [N, 85] -> (boxes cx,cy,w,h in letterbox pixels, person score)."""
    grids, strides = [], []
    for s in YOLOX_STRIDES:
        n = YOLOX_SIZE // s
        ys, xs = np.meshgrid(np.arange(n), np.arange(n), indexing="ij")  # row-major: y outer
        grids.append(np.stack([xs.ravel(), ys.ravel()], axis=1))
        strides.append(np.full(n * n, s))
    grid = np.concatenate(grids).astype(np.float64)
    stride = np.concatenate(strides).astype(np.float64)[:, None]
    p = raw.astype(np.float64)
    xy = (p[:, 0:2] + grid) * stride
    wh = np.exp(p[:, 2:4]) * stride
    score = p[:, 4] * p[:, 5 + PERSON_CLASS]
    return np.concatenate([xy, wh], axis=1), score


def run_yolox(session: ort.InferenceSession, rgb: np.ndarray, dump: Path | None) -> dict:
    x, r, new_w, new_h = yolox_letterbox(rgb)
    if dump:
        x.tofile(dump.with_suffix(".yolox_in.f32"))
    raw = session.run(["output"], {"images": x})[0][0]
    cxcywh, score = yolox_decode(raw)
    cand = np.nonzero(score > YOLOX_SCORE_THRESHOLD)[0]
    boxes = np.stack(
        [
            (cxcywh[cand, 0] - cxcywh[cand, 2] / 2) / r,
            (cxcywh[cand, 1] - cxcywh[cand, 3] / 2) / r,
            (cxcywh[cand, 0] + cxcywh[cand, 2] / 2) / r,
            (cxcywh[cand, 1] + cxcywh[cand, 3] / 2) / r,
        ],
        axis=1,
    )
    keep = nms(boxes, score[cand], YOLOX_NMS_IOU)
    return {
        "input_shape": list(x.shape),
        "input_sha256": tensor_sha256(x),
        "ratio": r,
        "resized_wh": [new_w, new_h],
        "raw_output_sha256": tensor_sha256(raw),
        "candidates": int(len(cand)),
        "persons": [
            {"box": [float(v) for v in boxes[i]], "score": float(score[cand[i]]), "anchor": int(cand[i])}
            for i in keep
        ],
    }


# ---------------------------------------------------------------- RetinaFace


def retinaface_priors(h: int, w: int) -> np.ndarray:
    """[N, 4] cx, cy, sw, sh, all relative to the image size."""
    out = []
    for step, min_sizes in zip(RETINA_STEPS, RETINA_MIN_SIZES):
        fh, fw = math.ceil(h / step), math.ceil(w / step)
        for i in range(fh):
            for j in range(fw):
                for ms in min_sizes:
                    out.append(((j + 0.5) * step / w, (i + 0.5) * step / h, ms / w, ms / h))
    return np.array(out, dtype=np.float64)


def retinaface_input(rgb: np.ndarray) -> np.ndarray:
    bgr = rgb[:, :, ::-1].astype(np.float32) - np.array(RETINA_MEAN_BGR, dtype=np.float32)
    return hwc_to_nchw(bgr)


def run_retinaface(session: ort.InferenceSession, rgb: np.ndarray, dump: Path | None) -> dict:
    h, w = rgb.shape[:2]
    x = retinaface_input(rgb)
    if dump:
        x.tofile(dump.with_suffix(".retina_in.f32"))
    loc, conf, landm = (o[0].astype(np.float64) for o in session.run(["loc", "conf", "landmarks"], {"input": x}))
    priors = retinaface_priors(h, w)
    assert priors.shape[0] == loc.shape[0], (priors.shape, loc.shape)
    v0, v1 = RETINA_VARIANCES
    cxcy = priors[:, 0:2] + loc[:, 0:2] * v0 * priors[:, 2:4]
    wh = priors[:, 2:4] * np.exp(loc[:, 2:4] * v1)
    scale = np.array([w, h, w, h], dtype=np.float64)
    boxes = np.concatenate([cxcy - wh / 2, cxcy + wh / 2], axis=1) * scale
    lms = np.concatenate(
        [priors[:, 0:2] + landm[:, 2 * k : 2 * k + 2] * v0 * priors[:, 2:4] for k in range(5)], axis=1
    ) * np.tile([w, h], 5)
    score = conf[:, 1]
    cand = np.nonzero(score > RETINA_SCORE_THRESHOLD)[0]
    keep = nms(boxes[cand], score[cand], RETINA_NMS_IOU)
    faces = [
        {
            "box": [float(v) for v in boxes[cand[i]]],
            "score": float(score[cand[i]]),
            "landmarks": [[float(lms[cand[i], 2 * k]), float(lms[cand[i], 2 * k + 1])] for k in range(5)],
            "prior": int(cand[i]),
        }
        for i in keep
    ]
    return {
        "input_shape": list(x.shape),
        "input_sha256": tensor_sha256(x),
        "num_priors": int(priors.shape[0]),
        "candidates": int(len(cand)),
        "faces": faces,
    }


# ---------------------------------------------------------------- SFace


def umeyama_similarity(src: np.ndarray, dst: np.ndarray) -> np.ndarray:
    """Least-squares similarity (rotation, uniform scale, translation; no reflection) mapping
    src points onto dst points (Umeyama 1991). Returns the 2x3 matrix M with dst ~ M @ [x, y, 1]."""
    n = src.shape[0]
    mu_s, mu_d = src.mean(axis=0), dst.mean(axis=0)
    s_c, d_c = src - mu_s, dst - mu_d
    var_s = (s_c**2).sum() / n
    cov = d_c.T @ s_c / n  # 2x2
    u, sig, vt = np.linalg.svd(cov)
    d = np.ones(2)
    if np.linalg.det(u) * np.linalg.det(vt) < 0:
        d[1] = -1.0
    rot = u @ np.diag(d) @ vt
    scale = (sig * d).sum() / var_s
    t = mu_d - scale * rot @ mu_s
    return np.concatenate([scale * rot, t[:, None]], axis=1)


def warp_affine(rgb: np.ndarray, m: np.ndarray, out_w: int, out_h: int) -> np.ndarray:
    """dst(x, y) = src(M^-1 [x, y, 1]) sampled bilinearly, zero outside (like cv2.warpAffine with
    INTER_LINEAR and a constant 0 border). Integer pixel coordinates are pixel centres."""
    a = np.vstack([m, [0.0, 0.0, 1.0]])
    inv = np.linalg.inv(a)
    xs, ys = np.meshgrid(np.arange(out_w, dtype=np.float64), np.arange(out_h, dtype=np.float64))
    sx = inv[0, 0] * xs + inv[0, 1] * ys + inv[0, 2]
    sy = inv[1, 0] * xs + inv[1, 1] * ys + inv[1, 2]
    return bilinear_sample(rgb, sx, sy)


def run_sface(session: ort.InferenceSession, rgb: np.ndarray, face: dict, dump: Path | None) -> dict:
    src = np.array(face["landmarks"], dtype=np.float64)
    m = umeyama_similarity(src, ARCFACE_TEMPLATE)
    aligned = warp_affine(rgb, m, SFACE_SIZE, SFACE_SIZE)  # RGB float32
    x = hwc_to_nchw(aligned)
    if dump:
        x.tofile(dump.with_suffix(".sface_in.f32"))
        Image.fromarray(np.clip(np.rint(aligned), 0, 255).astype(np.uint8)).save(dump.with_suffix(".aligned.png"))
    feat = session.run(["fc1"], {"data": x})[0][0].astype(np.float64)
    norm = float(np.linalg.norm(feat))
    return {
        "face_box": face["box"],
        "transform": [[float(v) for v in row] for row in m],
        "input_shape": list(x.shape),
        "input_sha256": tensor_sha256(x),
        "raw_norm": norm,
        "embedding": [float(v) for v in feat / norm],
    }


# ---------------------------------------------------------------- YuNet


def run_yunet(session: ort.InferenceSession, rgb: np.ndarray, dump: Path | None) -> dict:
    """Input: BGR 0..255 placed top-left on a zero canvas whose sides are rounded up to a multiple
    of 32. Per stride s the outputs are [1, (H/s)*(W/s), k], row-major over (row, col):
      score = sqrt(clip(cls, 0, 1) * clip(obj, 0, 1))
      cx = (col + bbox[0]) * s, cy = (row + bbox[1]) * s, w = exp(bbox[2]) * s, h = exp(bbox[3]) * s
      landmark k = ((col + kps[2k]) * s, (row + kps[2k+1]) * s)"""
    h, w = rgb.shape[:2]
    ph, pw = -(-h // 32) * 32, -(-w // 32) * 32
    canvas = np.zeros((ph, pw, 3), dtype=np.float32)
    canvas[:h, :w] = rgb[:, :, ::-1]
    x = hwc_to_nchw(canvas)
    names = [f"{k}_{s}" for k in ("cls", "obj", "bbox", "kps") for s in YUNET_STRIDES]
    outs = dict(zip(names, session.run(names, {"input": x})))
    boxes, scores, lms = [], [], []
    for s in YUNET_STRIDES:
        rows, cols = ph // s, pw // s
        cls = outs[f"cls_{s}"][0, :, 0].astype(np.float64)
        obj = outs[f"obj_{s}"][0, :, 0].astype(np.float64)
        bb = outs[f"bbox_{s}"][0].astype(np.float64)
        kp = outs[f"kps_{s}"][0].astype(np.float64)
        assert cls.shape[0] == rows * cols
        r, c = np.divmod(np.arange(rows * cols), cols)
        cx, cy = (c + bb[:, 0]) * s, (r + bb[:, 1]) * s
        bw, bh = np.exp(bb[:, 2]) * s, np.exp(bb[:, 3]) * s
        boxes.append(np.stack([cx - bw / 2, cy - bh / 2, cx + bw / 2, cy + bh / 2], axis=1))
        scores.append(np.sqrt(np.clip(cls, 0, 1) * np.clip(obj, 0, 1)))
        lm = np.empty((rows * cols, 10))
        lm[:, 0::2] = (c[:, None] + kp[:, 0::2]) * s
        lm[:, 1::2] = (r[:, None] + kp[:, 1::2]) * s
        lms.append(lm)
    boxes, scores, lms = np.concatenate(boxes), np.concatenate(scores), np.concatenate(lms)
    cand = np.nonzero(scores > YUNET_SCORE_THRESHOLD)[0]
    keep = nms(boxes[cand], scores[cand], YUNET_NMS_IOU)
    return {
        "input_shape": list(x.shape),
        "input_sha256": tensor_sha256(x),
        "output_shapes": {k: list(v.shape) for k, v in outs.items()},
        "candidates": int(len(cand)),
        "faces": [
            {
                "box": [float(v) for v in boxes[cand[i]]],
                "score": float(scores[cand[i]]),
                "landmarks": [[float(lms[cand[i], 2 * k]), float(lms[cand[i], 2 * k + 1])] for k in range(5)],
            }
            for i in keep
        ],
    }


# ---------------------------------------------------------------- main


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--models", type=Path, required=True, help="folder with the ONNX files")
    ap.add_argument("--out", type=Path, required=True, help="folder for golden_<image>.json")
    ap.add_argument("--dump-inputs", action="store_true", help="also write raw float32 input tensors")
    ap.add_argument("images", type=Path, nargs="+")
    args = ap.parse_args()
    args.out.mkdir(parents=True, exist_ok=True)

    yolox = make_session(args.models / "yolox_nano.onnx")
    retina = make_session(args.models / "retinaface_mnet025.onnx")
    sface = make_session(args.models / "sface_2021dec.onnx")
    yunet = make_session(args.models / "yunet_2023mar_dynamic.onnx")

    for path in args.images:
        rgb = load_rgb(path)
        dump = args.out / path.stem if args.dump_inputs else None
        result = {
            "image": path.name,
            "size_wh": [int(rgb.shape[1]), int(rgb.shape[0])],
            "onnxruntime": ort.__version__,
            "yolox": run_yolox(yolox, rgb, dump),
            "retinaface": run_retinaface(retina, rgb, dump),
            "yunet": run_yunet(yunet, rgb, dump),
        }
        faces = result["retinaface"]["faces"]
        result["sface"] = run_sface(sface, rgb, faces[0], dump) if faces else None
        out = args.out / f"golden_{path.stem}.json"
        out.write_text(json.dumps(result, indent=1) + "\n")
        print(f"{out}: {len(result['yolox']['persons'])} person(s), {len(faces)} RetinaFace face(s), "
              f"{len(result['yunet']['faces'])} YuNet face(s)")


if __name__ == "__main__":
    main()
