#!/usr/bin/env python3
"""Footing's import of a CVAT-for-images file against Datumaro's reading of the same file.

    datumaro_cvat_images.py FOOTING_BIN FILE.xml [--label NAME=body|face|skip ...]

Datumaro (the reference for CVAT for images) makes one item per <image> id in each subset;
Footing makes one frame per listed image of each (task, subset). Both must hold the same
images and, image by image, the same boxes of the labels mapped to body or face (coordinates
within 0.02 px: Datumaro keeps float32 rounded to two decimals; a rotated box as its
axis-aligned bounds, as Footing imports it). Images are compared as the multiset of their box
lists, so the order of subsets does not matter. Prints one line; exits 1 on a difference and
0 with "skipped" for a file that is not CVAT for images or that Datumaro does not read.
"""
import json
import logging
import math
import os
import shutil
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET
from collections import Counter

logging.disable(logging.WARNING)

from datumaro.components.annotation import AnnotationType  # noqa: E402
from datumaro.components.dataset import Dataset  # noqa: E402


def mapping_of(args):
    mapping = {"body": "body", "face": "face"}
    for i, a in enumerate(args):
        if a == "--label":
            name, _, to = args[i + 1].rpartition("=")
            mapping[name] = to
    return mapping


def datumaro_images(xml, mapping):
    """Per image: the sorted tuple of (target, x, y, w, h) boxes Datumaro reads."""
    tmp = tempfile.mkdtemp(prefix="footing_dm_")
    try:
        # Datumaro opens every image it lists: empty placeholders stand in for them.
        copy = os.path.join(tmp, os.path.basename(xml))
        shutil.copy(xml, copy)
        for _, el in ET.iterparse(xml):
            if el.tag == "image" and el.get("name"):
                for sub in ("", el.get("subset") or ""):
                    p = os.path.join(tmp, "images", sub, el.get("name"))
                    os.makedirs(os.path.dirname(p), exist_ok=True)
                    open(p, "wb").close()
            el.clear()
        ds = Dataset.import_from(copy, "cvat")
        labels = ds.categories().get(AnnotationType.label)
        images = []
        for item in ds:
            boxes = []
            for ann in item.annotations:
                if ann.type not in (AnnotationType.bbox, AnnotationType.rotated_bbox):
                    continue
                label = "" if ann.label is None else labels[ann.label].name
                target = mapping.get(label)
                if target not in ("body", "face"):
                    continue
                if ann.type == AnnotationType.bbox:
                    x, y, w, h = ann.x, ann.y, ann.w, ann.h
                else:
                    cx, cy, w, h, r = ann.cx, ann.cy, ann.w, ann.h, ann.r
                    if r % 360 != 0:
                        s, c = abs(math.sin(math.radians(r))), abs(math.cos(math.radians(r)))
                        w, h = w * c + h * s, w * s + h * c
                    x, y = cx - w / 2, cy - h / 2
                boxes.append((target, x, y, w, h))
            images.append(sorted(boxes))
        return images
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


def footing_images(bin, xml, args):
    tmp = tempfile.mkdtemp(prefix="footing_imp_")
    try:
        out = os.path.join(tmp, "p.footing.json")
        subprocess.run([bin, "import", xml, "-o", out, "--quiet", *args], check=True, capture_output=True)
        with open(out) as f:
            project = json.load(f)
        images = []
        for seq in project["dataset"]["sequences"]:
            frames = [[] for _ in range(seq["frame_count"])]
            for person in seq["persons"]:
                for target in ("body", "face"):
                    track = person.get(target)
                    for k in (track or {}).get("keyframes", []):
                        if not k.get("outside", False):
                            frames[k["frame"]].append((target, k["x"], k["y"], k["w"], k["h"]))
            images.extend(sorted(f) for f in frames)
        return images
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


def same(a, b):
    return a[0] == b[0] and all(abs(u - v) <= 0.02 for u, v in zip(a[1:], b[1:]))


def main(argv):
    bin, xml, args = argv[0], argv[1], argv[2:]
    name = os.path.basename(xml)
    text = open(xml, "rb").read()
    if b"<image" not in text or b"<track" in text:
        print(f"outside: {name}: not CVAT for images, skipped")
        return 0
    try:
        theirs = datumaro_images(xml, mapping_of(args))
    except Exception as e:  # noqa: BLE001 - Datumaro's own refusals are many kinds
        print(f"outside: {name}: Datumaro does not read it ({type(e).__name__}), skipped")
        return 0
    ours = footing_images(bin, xml, args)
    if len(ours) != len(theirs):
        print(f"FAIL: {name}: footing {len(ours)} images, datumaro {len(theirs)}")
        return 1
    # Each of Datumaro's images must find an image of Footing's with the same boxes.
    left = list(ours)
    for img in sorted(theirs):
        match = next((i for i, o in enumerate(left) if len(o) == len(img) and all(same(x, y) for x, y in zip(o, img))), None)
        if match is None:
            print(f"FAIL: {name}: datumaro's image with boxes {img} has no equal in footing's import")
            return 1
        left.pop(match)
    boxes = sum(len(i) for i in theirs)
    kinds = Counter(b[0] for i in theirs for b in i)
    print(f"outside: {name}: {len(theirs)} images, {boxes} boxes ({dict(kinds)}), the same as Datumaro's")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
