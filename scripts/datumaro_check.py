#!/usr/bin/env python3
"""Outside check: Datumaro (PyPI datumaro) reads what Footing exports and counts the same.

Usage: datumaro_check.py FORMAT PATH EXPECTED_TRACKS EXPECTED_BOXES
  FORMAT cvat      PATH = a CVAT for video or images 1.1 XML written by `footing export`
  FORMAT mot_seq   PATH = one MOT sequence folder (<seq>/gt/gt.txt + seqinfo.ini)

Counts visible boxes (Datumaro keeps a track's `outside` boxes as boxes with attribute outside=True)
and distinct identities (CVAT: the track_id Datumaro assigns per <track>, or our track_id attribute
in images dumps; MOT: the id column). Datumaro's CVAT importer wants every <image> to exist under
images/ beside the XML, so empty placeholder files are made in a scratch copy.
"""
import os
import shutil
import sys
import tempfile
import xml.etree.ElementTree as ET

from datumaro.components.annotation import AnnotationType
from datumaro.components.dataset import Dataset


def scratch_cvat(xml):
    tmp = tempfile.mkdtemp(prefix="footing_dm_")
    shutil.copy(xml, os.path.join(tmp, "annotations.xml"))
    for el in ET.parse(xml).getroot().iter("image"):
        p = os.path.join(tmp, "images", el.attrib["name"])
        os.makedirs(os.path.dirname(p), exist_ok=True)
        open(p, "wb").close()
    return tmp


def main():
    fmt, path, want_tracks, want_boxes = sys.argv[1], sys.argv[2], int(sys.argv[3]), int(sys.argv[4])
    tmp = scratch_cvat(path) if fmt == "cvat" else None
    try:
        ds = Dataset.import_from(tmp or path, fmt)
        boxes = 0
        tracks = set()
        for item in ds:
            for ann in item.annotations:
                if ann.type != AnnotationType.bbox or ann.attributes.get("outside"):
                    continue
                boxes += 1
                if "track_id" in ann.attributes:
                    tracks.add((ann.label, int(float(ann.attributes["track_id"]))))
        n_tracks = len({t for _, t in tracks})
    finally:
        if tmp:
            shutil.rmtree(tmp)
    print(f"datumaro {fmt} {os.path.basename(path.rstrip('/'))}: {n_tracks} tracks, {boxes} boxes; footing wrote {want_tracks} tracks, {want_boxes} boxes")
    if (n_tracks, boxes) != (want_tracks, want_boxes):
        sys.exit("FAIL: counts differ")


if __name__ == "__main__":
    main()
