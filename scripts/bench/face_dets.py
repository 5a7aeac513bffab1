#!/usr/bin/env python3
"""Write a long face-detection file with embeddings for timing `footing track --tracker botfacesort`.

usage: face_dets.py OUT.txt [--frames 45000] [--persons 6] [--dim 128] [--seed 1]
Rows `frame,-1,x,y,w,h,score,e0..e{dim-1}`: each person drifts across a 1280x720 image and
leaves/re-enters now and then; its vector is a fixed random unit vector plus noise (standard
library only, deterministic for a seed).
"""
import argparse
import math
import random


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("out")
    ap.add_argument("--frames", type=int, default=45000)
    ap.add_argument("--persons", type=int, default=6)
    ap.add_argument("--dim", type=int, default=128)
    ap.add_argument("--seed", type=int, default=1)
    a = ap.parse_args()
    rnd = random.Random(a.seed)

    def unit(v):
        n = math.sqrt(sum(x * x for x in v))
        return [x / n for x in v]

    base = [unit([rnd.gauss(0, 1) for _ in range(a.dim)]) for _ in range(a.persons)]
    phase = [rnd.uniform(0, 6.28) for _ in range(a.persons)]
    with open(a.out, "w") as f:
        for fr in range(1, a.frames + 1):
            for p in range(a.persons):
                if math.sin(fr / 400.0 + phase[p]) < -0.8:
                    continue  # out of view for a while
                x = 600 + 500 * math.sin(fr / 150.0 + phase[p])
                y = 300 + 100 * math.cos(fr / 90.0 + phase[p])
                v = unit([b + rnd.gauss(0, 0.15) for b in base[p]])
                f.write(f"{fr},-1,{x:.2f},{y:.2f},60.00,70.00,{rnd.uniform(0.55, 0.99):.3f}," + ",".join(f"{e:.5f}" for e in v) + "\n")


if __name__ == "__main__":
    main()
