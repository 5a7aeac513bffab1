#!/usr/bin/env python3
"""Time Datumaro's CVAT import of the XML that `footing bench` times (compare with its "CVAT video import").

Usage: bench_datumaro.py FOOTING_BIN   (with a Python that has datumaro installed)
"""
import os
import shutil
import subprocess
import sys
import tempfile
import time

from datumaro.components.dataset import Dataset


def main():
    bin = sys.argv[1]
    work = tempfile.mkdtemp(prefix="footing_dm_bench_")
    try:
        p = os.path.join(work, "g.footing.json")
        # The same dataset `footing bench` generates: 45,000 frames, 10 persons, a keyframe on every frame, seed 1.
        subprocess.run([bin, "generate", "-o", p, "--frames", "45000", "--persons", "10", "--key-every", "1", "--seed", "1", "-q"], check=True)
        os.makedirs(os.path.join(work, "dm"))
        xml = os.path.join(work, "dm", "annotations.xml")
        subprocess.run([bin, "export", p, "--format", "cvat-video", "-o", xml, "-q"], check=True)
        t = time.time()
        ds = Dataset.import_from(os.path.join(work, "dm"), "cvat")
        n = sum(len(item.annotations) for item in ds)
        print(f"datumaro cvat import: {time.time() - t:.2f} s for {os.path.getsize(xml) >> 20} MB, {n} annotations")
        out = subprocess.run([bin, "bench", "--repeats", "3"], check=True, capture_output=True, text=True).stdout
        print(next(l for l in out.splitlines() if l.startswith("CVAT video import")))
    finally:
        shutil.rmtree(work)


if __name__ == "__main__":
    main()
