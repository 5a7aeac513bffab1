#!/usr/bin/env python3
"""Count, independently of Footing, the boxes a CVAT XML file holds per target (standard library only).

    cvat_count.py FILE [--label NAME=body|face|skip ...]

A box is a <box> with outside="0" (or no outside) in a <track> (video) or an <image> (images)
whose label maps to body or face; `body` and `face` map to themselves. CVAT writes every frame
of a track, so this is the number of boxes a reader that re-interpolates from keyframes must
give too. Prints {"body": N, "face": M, "persons": P}: persons are distinct tracks (video) or
boxes with their person_id/track_id attribute (images; a box without one is a person alone).
"""
import json
import sys
import xml.etree.ElementTree as ET


def main(argv):
    path, mapping = argv[0], {"body": "body", "face": "face"}
    for i, a in enumerate(argv):
        if a == "--label":
            name, _, to = argv[i + 1].rpartition("=")
            mapping[name] = to
    root = ET.parse(path).getroot()
    counts = {"body": 0, "face": 0}
    persons = set()
    for n, track in enumerate(root.iter("track")):
        target = mapping.get(track.get("label"))
        if target in counts:
            visible = [b for b in track.findall("box") if b.get("outside", "0") in ("0", "false", "False")]
            counts[target] += len(visible)
            if visible:
                persons.add(("track", n))
    for image in root.iter("image"):
        for n, b in enumerate(image.findall("box")):
            target = mapping.get(b.get("label"))
            if target in counts:
                counts[target] += 1
                attrs = {a.get("name"): a.text for a in b.findall("attribute")}
                who = attrs.get("person_id") or attrs.get("track_id")
                persons.add(("id", who) if who else (image.get("id"), n))
    counts["persons"] = len(persons)
    print(json.dumps(counts, sort_keys=True))


if __name__ == "__main__":
    main(sys.argv[1:])
