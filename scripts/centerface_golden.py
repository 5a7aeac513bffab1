#!/usr/bin/env python3
"""Golden CenterFace detections, computed by deface's own code (PyPI deface 1.5.0, its
`deface.centerface.CenterFace` with the onnxruntime backend), for tests/detect.rs.

deface feeds the model the frame as RGB 0..255 and stretches it to sides that are multiples of
32; the test photos already have such sides (512x512, 640x480), so there the frame goes in as it
is and Footing's pipeline (which pads instead of stretching) must give the same faces.

Needs: numpy, onnx, onnxruntime, opencv-python-headless, pillow, and deface installed with
--no-deps (its other dependencies are for its video CLI):
  pip install onnx onnxruntime==1.32.0 opencv-python-headless pillow && pip install --no-deps deface==1.5.0
Usage:
  python scripts/centerface_golden.py --out tests/golden/detect IMAGE [IMAGE ...]
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import numpy as np
import onnxruntime
from PIL import Image

import deface
from deface.centerface import CenterFace

# Below deface's command-line default (`--thresh 0.2`), so that weak candidates and NMS are checked too.
THRESHOLD = 0.05


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", type=Path, required=True, help="folder for centerface_<image>.json")
    ap.add_argument("images", type=Path, nargs="+")
    args = ap.parse_args()
    args.out.mkdir(parents=True, exist_ok=True)
    net = CenterFace(backend="onnxrt", override_execution_provider="CPUExecutionProvider")
    for path in args.images:
        rgb = np.asarray(Image.open(path).convert("RGB"), dtype=np.uint8)
        h, w = rgb.shape[:2]
        assert w % 32 == 0 and h % 32 == 0, f"{path}: {w}x{h} would be stretched by deface"
        dets, lms = net(rgb, threshold=THRESHOLD)
        faces = [
            {
                "box": [float(v) for v in d[:4]],
                "score": float(d[4]),
                "landmarks": [[float(l[2 * k]), float(l[2 * k + 1])] for k in range(5)],
            }
            for d, l in zip(dets, lms)
        ]
        faces.sort(key=lambda f: -f["score"])
        result = {
            "image": path.name,
            "deface": deface.__version__,
            "onnxruntime": onnxruntime.__version__,
            "threshold": THRESHOLD,
            "input_shape": [1, 3, h, w],
            "faces": faces,
        }
        (args.out / f"centerface_{path.stem}.json").write_text(json.dumps(result, indent=1) + "\n")


if __name__ == "__main__":
    main()
