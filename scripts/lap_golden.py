#!/usr/bin/env python3
"""Golden assignments from the `lap` package, as the official ByteTrack and BoT-SORT call it.

Writes tests/golden/lap/cases.json: random small cost matrices with many ties (dyadic grids, many
entries at exactly 1.0 as zero-IoU pairs give, and decimal steps whose differences round, where an
epsilon comparison and lap's exact ones part ways; costs stored as IEEE-754 bit patterns), each solved by `lap.lapjv(cost, extend_cost=True, cost_limit=limit)` (the trackers' call) and,
for square ones, by plain `lap.lapjv(cost)`. Footing's own Jonker-Volgenant must reproduce every x and y.

Usage: python scripts/lap_golden.py [OUT.json]   (needs numpy and lap; default OUT: the committed file;
the lap version is recorded in it). CI regenerates it and checks the cases equal the committed ones.
"""
import json
import os
import sys
from importlib.metadata import version

import lap
import numpy as np


def bits(a):
    return np.ascontiguousarray(a, dtype=np.float64).ravel().view(np.uint64).tolist()


def main():
    rng = np.random.RandomState(20261215)
    cases = []
    for k in range(1500):
        rows, cols = int(rng.randint(1, 15)), int(rng.randint(1, 15))
        style = k % 4
        if style == 0:    # few distinct values: ties everywhere
            cost = rng.randint(0, 5, size=(rows, cols)) / 4.0
        elif style == 1:  # tracker-like: 1 - IoU on a 1/64 grid, many pairs with no overlap (1.0)
            cost = np.where(rng.rand(rows, cols) < 0.5, 1.0, rng.randint(0, 65, size=(rows, cols)) / 64.0)
        elif style == 2:  # fine grid, rare ties
            cost = rng.randint(0, 1025, size=(rows, cols)) / 1024.0
        else:             # decimal steps as 1 - IoU gives them: sums and differences round
            cost = 1.0 - rng.randint(0, 11, size=(rows, cols)) / 10.0
        limit = float(rng.choice([0.5, 0.7, 0.8, 0.9, 1.0]))
        _, x, y = lap.lapjv(cost, extend_cost=True, cost_limit=limit)
        cases.append({"rows": rows, "cols": cols, "limit": limit, "cost": bits(cost),
                      "x": x.tolist(), "y": y.tolist()})
        if rows == cols:
            _, x, y = lap.lapjv(cost)
            cases.append({"rows": rows, "cols": cols, "limit": None, "cost": bits(cost),
                          "x": x.tolist(), "y": y.tolist()})
    out = sys.argv[1] if len(sys.argv) > 1 else \
        os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tests", "golden", "lap", "cases.json")
    with open(out, "w", encoding="utf-8") as f:
        json.dump({"lap": version("lap"), "numpy": np.__version__, "cases": cases}, f, separators=(",", ":"))
    print(f"{len(cases)} cases -> {out}")


if __name__ == "__main__":
    main()
