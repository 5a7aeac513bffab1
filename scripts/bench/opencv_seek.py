#!/usr/bin/env python3
"""OpenCV's random seek on a video, the way a Python annotation script does it: one warm
VideoCapture, set CAP_PROP_POS_FRAMES, read. The same 40 frame numbers as `footing bench
--media` (Footing's Rng, seed 42), so the two columns of docs/benchmarks.md compare like
for like. Needs PyPI opencv-python-headless.

    python3 scripts/bench/opencv_seek.py VIDEO [--json]
"""
import json
import sys
import time

import cv2


class Rng:
    """footing::generate::Rng (splitmix64), to draw the same frames as the Rust bench."""

    def __init__(self, seed):
        self.state = (seed ^ 0x9E3779B97F4A7C15) & 0xFFFFFFFFFFFFFFFF

    def next_u64(self):
        self.state = (self.state + 0x9E3779B97F4A7C15) & 0xFFFFFFFFFFFFFFFF
        z = self.state
        z = ((z ^ (z >> 30)) * 0xBF58476D1CE4E5B9) & 0xFFFFFFFFFFFFFFFF
        z = ((z ^ (z >> 27)) * 0x94D049BB133111EB) & 0xFFFFFFFFFFFFFFFF
        return z ^ (z >> 31)

    def below(self, lo, hi):
        return lo + self.next_u64() % max(hi - lo, 1)


def main():
    path = sys.argv[1]
    cap = cv2.VideoCapture(path)
    n = int(cap.get(cv2.CAP_PROP_FRAME_COUNT))
    ok, _ = cap.read()
    assert ok, f"OpenCV cannot read {path}"
    rng = Rng(42)
    times = []
    for _ in range(40):
        k = rng.below(0, n)
        t = time.perf_counter()
        cap.set(cv2.CAP_PROP_POS_FRAMES, k)
        ok, _ = cap.read()
        times.append((time.perf_counter() - t) * 1e3)
        assert ok, f"frame {k}"
    times.sort()
    stats = {"p50": times[len(times) // 2], "p95": times[min(len(times) * 95 // 100, len(times) - 1)], "max": times[-1]}
    if "--json" in sys.argv:
        print(json.dumps({"media": path, "frames": n, "opencv_seek_ms": stats, "opencv": cv2.__version__}))
    else:
        print(f"OpenCV {cv2.__version__} random seek: {stats['p50']:.1f} ms p50, {stats['p95']:.1f} ms p95, {stats['max']:.1f} ms max (40 seeks, {n} frames)")


if __name__ == "__main__":
    main()
