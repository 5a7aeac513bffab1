#!/usr/bin/env python3
"""Outside check: `footing eval --gt-folder` against TrackEval itself on real MOT17 ground truth, with
MOT17's preprocessing on (distractor matching, zero-marked and non-pedestrian rows), for trackers
nobody tuned Footing on.

Usage: trackeval_mot17_compare.py FOOTING_BIN SHARED/outside/mot/MOT17-MPNTrack WORKDIR

The trackers are made here from the ground truth with a fixed seed, each stressing one part of
TrackEval's rules (`mot_challenge_2d_box.py`):
- bytetrack: `footing track` on jittered detections of every visible row (distractors and occluders
  too), with misses and false positives: a realistic tracker, full-precision floats.
- copies: every ground-truth row of every class and zero-marked ones, copied exactly (IoU 1 ties
  where rows coincide), ids permuted and written as floats (`12.0`), id 0, ids up to 10^6.
- half: boxes at IoU exactly 0.5 of a ground-truth row (half or double width), at the edge of the
  distractor match's `0.5 - eps`, and boxes between two rows, overlapping both alike; seven columns.
- sparse: every third frame, ids swapped at random between two people and tracks cut: IDSW, Frag.
- negative: some people's ids negative, as trackers write tentative tracks. TrackEval relabels with
  `id_map[ids]`, and NumPy reads a negative index from the end: id u < 0 becomes one identity with
  id u + max + 1 where that exists (never in the same frame here: TrackEval would stop).
- fractions: frames written `12.0`, ids `7.25`: TrackEval's `int(float(x))` and `astype(int)`;
  semicolons between the columns, a space after each, CRLF line ends (its `csv.Sniffer` dialect).
TrackEval runs in-process (MotChallenge2DBox, BENCHMARK MOT17, SEQMAP_FILE for a subset); every HOTA
field at every alpha and every CLEAR/Identity/Count field of every sequence and COMBINED must agree
to 1e-9, and the printed tables must be TrackEval's line for line. Then files TrackEval refuses must be refused by Footing too, saying why: a tracker row of
class 2, a negative id beyond NumPy's table, two ids one to TrackEval in one frame, a blank line,
rows of six columns, and a ground truth row of class 14 (in a copy of one sequence's ground truth, made in WORKDIR).
And TrackEval's own command line (`run_mot_challenge.py`'s options, parsed by TrackEval's parser) given
to both as it is, on a flat copy of five sequences (SKIP_SPLIT_FOL, TRACKER_SUB_FOLDER '', METRICS
subsets, VACE, OUTPUT_SUB_FOLDER, TRACKER_DISPLAY_NAMES, DO_PREPROC False, PRINT_ONLY_COMBINED, GT_LOC_FORMAT):
the same files and tables.
"""
import csv
import io
import json
import os
import random
import subprocess
import sys

import trackeval

SEQS = ["MOT17-02-FRCNN", "MOT17-05-SDP", "MOT17-09-DPM", "MOT17-11-SDP", "MOT17-13-DPM"]


def gt_rows(root, seq):
    rows = []
    for line in open(f"{root}/gt/mot_challenge/MOT17-train/{seq}/gt/gt.txt"):
        c = line.strip().split(",")
        if len(c) >= 9:
            rows.append((int(c[0]), int(c[1]), *map(float, c[2:6]), int(c[6]), int(c[7]), float(c[8])))
    return rows


def write(path, lines):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as f:
        f.writelines(lines)


def bytetrack(bin, work, rows, rng):
    dets = []
    for frame, _, x, y, w, h, _, _, vis in rows:
        if vis < 0.1 or rng.random() < 0.12:
            continue
        s = 0.04 * (w + h) / 2
        dets.append(f"{frame},-1,{x + rng.gauss(0, s)},{y + rng.gauss(0, s)},{w * rng.uniform(0.92, 1.08)},"
                    f"{h * rng.uniform(0.92, 1.08)},{rng.uniform(0.2, 1.0)},-1,-1,-1\n")
        if rng.random() < 0.03:
            dets.append(f"{frame},-1,{rng.uniform(0, 1800)},{rng.uniform(0, 900)},{rng.uniform(20, 120)},"
                        f"{rng.uniform(60, 300)},{rng.uniform(0.2, 0.9)},-1,-1,-1\n")
    dets.sort(key=lambda l: int(l.split(",", 1)[0]))
    write(f"{work}/dets.txt", dets)
    out = f"{work}/bt.txt"
    subprocess.run([bin, "track", f"{work}/dets.txt", "-o", out, "--quiet"], check=True)
    return open(out).readlines()


def copies(rows, rng):
    ids = sorted({r[1] for r in rows})
    new = list(range(len(ids)))
    rng.shuffle(new)
    perm = {old: (0 if n == 0 else n * 997 % 1_000_003) for old, n in zip(ids, new)}
    return [f"{f},{perm[i]}.0,{x},{y},{w},{h},1,-1,-1,-1\n" for f, i, x, y, w, h, *_ in rows]


def half(rows, rng):
    out, by_frame = [], {}
    for r in rows:
        by_frame.setdefault(r[0], []).append(r)
    for f, frame_rows in sorted(by_frame.items()):
        for k, (_, i, x, y, w, h, _, cls, _) in enumerate(frame_rows):
            choice = rng.random()
            if choice < 0.35:
                out.append(f"{f},{i},{x},{y},{w / 2},{h},0.9\n")  # IoU exactly 0.5
            elif choice < 0.6:
                out.append(f"{f},{i},{x},{y},{w * 2},{h},0.9\n")  # IoU exactly 0.5 too
            elif choice < 0.7 and k + 1 < len(frame_rows):
                # Between this row and the next, overlapping both: the match's ties and near-ties.
                o = frame_rows[k + 1]
                out.append(f"{f},{i},{(x + o[2]) / 2},{(y + o[3]) / 2},{(w + o[4]) / 2},{(h + o[5]) / 2},0.8\n")
            elif choice < 0.9:
                out.append(f"{f},{i},{x + rng.uniform(-3, 3)},{y},{w},{h + rng.uniform(-3, 3)},0.7\n")
    return out


def sparse(rows, rng):
    swap = {}
    out = []
    for f, i, x, y, w, h, zero, cls, vis in rows:
        if f % 3 or cls != 1:
            continue
        if rng.random() < 0.002:
            swap[i] = rng.choice([r[1] for r in rows[:200]])
        tid = swap.get(i, i) + (1000 if (f // 150) % 2 and i % 4 == 0 else 0)
        out.append(f"{f},{tid},{x},{y},{w},{h},1,-1,-1,-1\n")
    seen, unique = set(), []
    for l in out:  # a swap may give two rows of a frame one id: keep the first, as a tracker would
        key = tuple(l.split(",")[:2])
        if key not in seen:
            seen.add(key)
            unique.append(l)
    return unique


def negative(rows, rng):
    people = [r for r in rows if r[7] == 1]
    flip = {i for i in {r[1] for r in people} if i % 7 == 3}
    top = max(r[1] for r in people if r[1] not in flip)
    frames = {}
    for r in people:
        frames.setdefault(r[0], set()).add(r[1])
    out = []
    for f, i, x, y, w, h, *_ in people:
        if i in flip:
            partner = top + 1 - i  # the id NumPy's table reads for -i
            if partner in frames[f] and partner not in flip:
                continue  # both in one frame: TrackEval refuses the file; a miss instead
            i = -i
        out.append(f"{f},{i},{x},{y},{w},{h},1,-1,-1,-1\n")
    return out


def fractions(rows, rng):
    return [f"{f}.0; {i + 0.25}; {x}; {y}; {w}; {h}; {rng.uniform(0, 1)}\r\n" for f, i, x, y, w, h, z, cls, _ in rows if cls == 1 and f % 2]


def refusals(bin, root, work):
    """Files TrackEval stops at, each with TrackEval's words and Footing's."""
    seq = SEQS[0]
    rows = [r for r in gt_rows(root, seq) if r[7] == 1]
    top = max(r[1] for r in rows)
    line = lambda r, i=None, cls=-1: f"{r[0]},{r[1] if i is None else i},{r[2]},{r[3]},{r[4]},{r[5]},1,{cls},-1,-1\n"
    first = [r for r in rows if r[0] == rows[0][0]]
    cases = {
        "car": ([line(r, cls=2 if k == 3 else -1) for k, r in enumerate(rows)], "only valid for pedestrian class", "only the pedestrian class"),
        "beyond": ([line(r, -5 * top if k == 10 else None) for k, r in enumerate(rows)], "Unknown error", "IndexError"),
        "together": ([line(r, first[1][1] - top - 1 if r is first[0] else None) for r in rows], "same ID more than once", "are one id to TrackEval"),
        "blank": ([line(r) for r in rows[:40]] + ["\n"] + [line(r) for r in rows[40:]], "invalidly formatted", "a blank line"),
        "six": ([",".join(line(r).split(",")[:6]) + "\n" for r in rows], "Unknown error", "needs at least 7"),
    }
    trackers = f"{work}/refused"
    for name, (lines, _, _) in cases.items():
        write(f"{trackers}/MOT17-train/{name}/data/{seq}.txt", lines)
    seqmap = f"{work}/seqmap-one.txt"
    write(seqmap, ["name\n", seq + "\n"])
    # A ground-truth copy with one row of class 14, and a tracker with a box on its frame.
    gt_root = f"{work}/gt14"
    src = f"{root}/gt/mot_challenge/MOT17-train/{seq}"
    gt_lines = open(f"{src}/gt/gt.txt").readlines()
    c = gt_lines[5].split(",")
    c[7] = "14"
    gt_lines[5] = ",".join(c)
    write(f"{gt_root}/MOT17-train/{seq}/gt/gt.txt", gt_lines)
    write(f"{gt_root}/MOT17-train/{seq}/seqinfo.ini", open(f"{src}/seqinfo.ini").readlines())
    write(f"{work}/refused14/MOT17-train/t/data/{seq}.txt", [line(r) for r in rows])
    runs = [(root + "/gt/mot_challenge", trackers, name, te, ours) for name, (_, te, ours) in cases.items()]
    runs.append((gt_root, f"{work}/refused14", "t", "invalid gt classes", "none of MOTChallenge's classes"))
    for gt_folder, tr_folder, name, te_words, our_words in runs:
        _, msgs = trackeval_results(gt_folder, tr_folder, [name], seqmap)
        assert te_words in msgs[name], f"TrackEval on {name}: {msgs[name]}"
        out = subprocess.run([bin, "eval", "--gt-folder", gt_folder, "--trackers-folder", tr_folder, "--benchmark", "MOT17",
                              "--split", "train", "--seqmap", seqmap, "--tracker", name], capture_output=True, text=True)
        if out.returncode == 0 or our_words not in out.stderr:
            sys.exit(f"FAIL: TrackEval refuses {name} ({msgs[name].strip().splitlines()[-1]}); footing: rc {out.returncode}, {out.stderr.strip()}")
        print(f"trackeval vs footing MOT17/{name}: both refuse it; footing: {out.stderr.strip().splitlines()[-1]}")


def trackeval_results(gt_folder, trackers, names, seqmap=None, benchmark="MOT17", print_results=False, output_folder=None):
    """TrackEval in-process on one folder layout: (results, messages) per tracker; with
    output_folder, its pedestrian_summary.txt and pedestrian_detailed.csv per tracker there."""
    ec = trackeval.Evaluator.get_default_eval_config()
    files = output_folder is not None
    ec.update(PRINT_RESULTS=print_results, PRINT_CONFIG=False, TIME_PROGRESS=False, OUTPUT_SUMMARY=files, OUTPUT_DETAILED=files,
              PLOT_CURVES=False, USE_PARALLEL=False, DISPLAY_LESS_PROGRESS=True, LOG_ON_ERROR=None, BREAK_ON_ERROR=False)
    dc = trackeval.datasets.MotChallenge2DBox.get_default_dataset_config()
    dc.update(GT_FOLDER=gt_folder, TRACKERS_FOLDER=trackers, BENCHMARK=benchmark, SPLIT_TO_EVAL="train",
              TRACKERS_TO_EVAL=names, SEQMAP_FILE=seqmap, PRINT_CONFIG=False, OUTPUT_FOLDER=output_folder)
    res, msg = trackeval.Evaluator(ec).evaluate([trackeval.datasets.MotChallenge2DBox(dc)],
                                                [trackeval.metrics.HOTA(), trackeval.metrics.CLEAR(), trackeval.metrics.Identity()])
    return res["MotChallenge2DBox"], msg["MotChallenge2DBox"]


def field_diffs(te, raw):
    """(metric.field, |footing − TrackEval|) for every field of one sequence's results, HOTA at every alpha."""
    for metric in ("HOTA", "CLEAR", "Identity", "Count"):
        for k, x in te[metric].items():
            want = [float(a) for a in x] if getattr(x, "ndim", 0) > 0 else [float(x)]
            mine = raw[metric][k] if isinstance(raw[metric][k], list) else [raw[metric][k]]
            d = max(abs(float(a) - b) for a, b in zip(mine, want)) if len(mine) == len(want) else float("inf")
            yield f"{metric}.{k}", d, mine, want


def same_files(work, names):
    """TrackEval's result files against `footing eval --output-folder`'s, byte for byte (on a
    difference, the first field that differs is named)."""
    fields = 0
    for name in names:
        te, ft = f"{work}/te-files/{name}", f"{work}/footing-files/{name}"
        for file in ["pedestrian_summary.txt", "pedestrian_detailed.csv"]:
            with open(f"{te}/{file}", "rb") as a, open(f"{ft}/{file}", "rb") as b:
                theirs, ours = a.read().decode(), b.read().decode()
            t_rows = list(csv.reader(io.StringIO(theirs), delimiter="," if file.endswith("csv") else " "))
            o_rows = list(csv.reader(io.StringIO(ours), delimiter="," if file.endswith("csv") else " "))
            fields += sum(len(r) for r in t_rows[1:])
            if theirs == ours:
                continue
            for i, (tr, orow) in enumerate(zip(t_rows, o_rows)):
                for j, (x, y) in enumerate(zip(tr, orow)):
                    if x != y:
                        sys.exit(f"FAIL: {name} {file} line {i + 1} field {t_rows[0][j]}: TrackEval writes {x}, footing {y}")
            sys.exit(f"FAIL: {name} {file}: {len(t_rows)} lines from TrackEval, {len(o_rows)} from footing (or line ends differ)")
    print(f"trackeval vs footing MOT17 result files ({len(names)} trackers): pedestrian_summary.txt and pedestrian_detailed.csv "
          f"byte-identical ({fields} fields)")


def table_blocks(text):
    """The metric tables of a printed summary: from each `HOTA: …`/`CLEAR: …` header to its blank line."""
    blocks, current = [], None
    for line in text.splitlines():
        if any(line.startswith(m + ": ") for m in ("HOTA", "CLEAR", "Identity", "Count")):
            current = [line.rstrip()]
            blocks.append(current)
        elif current is not None and line.strip():
            current.append(line.rstrip())
        else:
            current = None
    return blocks


def same_tables(bin, root, trackers, seqmap, name):
    """TrackEval's printed tables (PRINT_RESULTS) against `footing eval` without --json, line for line."""
    import contextlib
    import io
    printed = io.StringIO()
    with contextlib.redirect_stdout(printed):
        trackeval_results(f"{root}/gt/mot_challenge", trackers, [name], seqmap, print_results=True)
    theirs = table_blocks(printed.getvalue())
    out = subprocess.run([bin, "eval", "--gt-folder", f"{root}/gt/mot_challenge", "--trackers-folder", trackers, "--benchmark", "MOT17",
                          "--split", "train", "--seqmap", seqmap, "--tracker", name], capture_output=True, text=True, check=True)
    ours = table_blocks(out.stdout)
    assert len(theirs) == 4, printed.getvalue()
    for a, b in zip(theirs, ours + [[]] * 4):
        for k, (x, y) in enumerate(zip(a, b + [""] * len(a))):
            if x != y:
                sys.exit(f"FAIL: printed table {a[0].split(':')[0]} line {k + 1}:\n  TrackEval «{x}»\n  footing   «{y}»")
    print(f"trackeval vs footing MOT17/{name}: the printed HOTA, CLEAR, Identity and Count tables are equal, {sum(map(len, theirs))} lines")


def mot20_rule(bin, root, work):
    """MOT20's rule (class 6, non-motorised vehicle, a distractor too) on MOT17-05's ground truth,
    which has 11 class-6 rows: the sequence copied into WORKDIR under MOT20-train, every row
    copied as a tracker box."""
    seq = "MOT17-05-SDP"
    src = f"{root}/gt/mot_challenge/MOT17-train/{seq}"
    gt_root = f"{work}/gt20"
    write(f"{gt_root}/MOT20-train/{seq}/gt/gt.txt", open(f"{src}/gt/gt.txt").readlines())
    write(f"{gt_root}/MOT20-train/{seq}/seqinfo.ini", open(f"{src}/seqinfo.ini").readlines())
    write(f"{gt_root}/seqmaps/MOT20-train.txt", ["name\n", seq + "\n"])
    trackers = f"{work}/trackers20"
    write(f"{trackers}/MOT20-train/copies/data/{seq}.txt", copies(gt_rows(root, seq), random.Random(20)))
    res, _ = trackeval_results(gt_root, trackers, ["copies"], benchmark="MOT20")
    out = subprocess.run([bin, "eval", "--gt-folder", gt_root, "--trackers-folder", trackers, "--benchmark", "MOT20", "--split", "train",
                          "--json"], capture_output=True, text=True, check=True)
    te = res["copies"][seq]["pedestrian"]
    worst = max(d for _, d, _, _ in field_diffs(te, json.loads(out.stdout)["copies"][seq]["raw"]))
    if worst > 1e-9:
        sys.exit(f"FAIL: MOT20's rule: footing differs from TrackEval by {worst}")
    print(f"trackeval vs footing MOT20 rule on {seq}: Dets {int(te['Count']['Dets'])} (class-6 boxes removed), max |diff| {worst:.1e}")


def run_mot_challenge(args):
    """TrackEval's `scripts/run_mot_challenge.py` on the command line `args`, in-process: its
    default configs, its parser (`trackeval.cli.modify_with_cmd_line`, argparse as the script's),
    its metric choice by name. Prints what the script prints."""
    from trackeval.cli.modify_with_cmd_line import modify_with_cmd_line
    eval_config = trackeval.Evaluator.get_default_eval_config()
    eval_config["DISPLAY_LESS_PROGRESS"] = False
    dataset_config = trackeval.datasets.MotChallenge2DBox.get_default_dataset_config()
    metrics_config = {"METRICS": ["HOTA", "CLEAR", "Identity"], "THRESHOLD": 0.5}
    config = {**eval_config, **dataset_config, **metrics_config}
    modify_with_cmd_line(config, args)
    # argparse gives the settings whose default is None a list (nargs='+'); the dataset wants one
    # path and crashes on the list (TrackEval issue #80). The workaround of that issue, as users run it.
    for setting in ("SEQMAP_FILE", "SEQMAP_FOLDER", "OUTPUT_FOLDER"):
        if isinstance(config[setting], list):
            assert len(config[setting]) == 1, setting
            config[setting] = config[setting][0]
    pick = lambda defaults: {k: v for k, v in config.items() if k in defaults}
    eval_config, dataset_config, metrics_config = pick(eval_config), pick(dataset_config), pick(metrics_config)
    metrics = [m(metrics_config) for m in (trackeval.metrics.HOTA, trackeval.metrics.CLEAR, trackeval.metrics.Identity, trackeval.metrics.VACE)
               if m.get_name() in metrics_config["METRICS"]]
    return trackeval.Evaluator(eval_config).evaluate([trackeval.datasets.MotChallenge2DBox(dataset_config)], metrics)


def pasted_command_lines(bin, root, work):
    """TrackEval's command line given as it is to both: a flat layout as DanceTrack's and
    SportsMOT's (SKIP_SPLIT_FOL, TRACKER_SUB_FOLDER ''), METRICS subsets, OUTPUT_SUB_FOLDER, display
    names, DO_PREPROC False; the result files byte for byte and the printed tables line for line."""
    import contextlib
    flat = f"{work}/flat"
    names = ["bytetrack", "copies", "sparse"]
    for seq in SEQS:
        src = f"{root}/gt/mot_challenge/MOT17-train/{seq}"
        write(f"{flat}/gt/{seq}/gt/gt.txt", open(f"{src}/gt/gt.txt").readlines())
        write(f"{flat}/gt/{seq}/seqinfo.ini", open(f"{src}/seqinfo.ini").readlines())
        # Where a GT_LOC_FORMAT of `{gt_folder}/{seq}.txt` looks: the ground truth less every tenth
        # row, so that reading the default place instead shows.
        write(f"{flat}/gt/{seq}.txt", [line for k, line in enumerate(open(f"{src}/gt/gt.txt")) if k % 10])
        for name in names:
            write(f"{flat}/trackers/{name}/{seq}.txt", open(f"{work}/trackers/MOT17-train/{name}/data/{seq}.txt").readlines())
        # DanceTrack's shape: one tracker's files straight in TRACKERS_FOLDER (TRACKERS_TO_EVAL '').
        write(f"{flat}/one/{seq}.txt", open(f"{work}/trackers/MOT17-train/bytetrack/data/{seq}.txt").readlines())
    write(f"{flat}/val_seqmap.txt", ["name\n"] + [s + "\n" for s in SEQS])
    common = ["--GT_FOLDER", f"{flat}/gt", "--TRACKERS_FOLDER", f"{flat}/trackers", "--SPLIT_TO_EVAL", "val", "--SKIP_SPLIT_FOL", "True",
              "--TRACKER_SUB_FOLDER", "", "--SEQMAP_FILE", f"{flat}/val_seqmap.txt", "--TRACKERS_TO_EVAL", *names,
              "--USE_PARALLEL", "False", "--PLOT_CURVES", "False", "--PRINT_CONFIG", "False", "--TIME_PROGRESS", "False"]
    cases = {
        "flat-hota-identity": ["--METRICS", "HOTA", "Identity", "--TRACKER_DISPLAY_NAMES", "ByteTrack", "Copies", "Sparse", "--OUTPUT_SUB_FOLDER", "eval"],
        "flat-no-preproc": ["--DO_PREPROC", "False", "--METRICS", "CLEAR", "--PRINT_ONLY_COMBINED", "True"],
        # TrackEval's README example asks for VACE too.
        "flat-vace": ["--METRICS", "HOTA", "CLEAR", "Identity", "VACE"],
        "flat-gt-loc-format": ["--GT_LOC_FORMAT", "{gt_folder}/{seq}.txt"],
    }
    dancetrack = ["--GT_FOLDER", f"{flat}/gt", "--TRACKERS_FOLDER", f"{flat}/one", "--SPLIT_TO_EVAL", "val", "--SKIP_SPLIT_FOL", "True",
                  "--TRACKER_SUB_FOLDER", "", "--SEQMAP_FILE", f"{flat}/val_seqmap.txt", "--TRACKERS_TO_EVAL", "",
                  "--METRICS", "HOTA", "CLEAR", "Identity", "--USE_PARALLEL", "True", "--NUM_PARALLEL_CORES", "8", "--PLOT_CURVES", "False"]
    runs = [(case, common + extra, names) for case, extra in cases.items()] + [("flat-dancetrack", dancetrack, [""])]
    for case, line, trackers in runs:
        sub = "eval" if "--OUTPUT_SUB_FOLDER" in line else ""
        printed = io.StringIO()
        with contextlib.redirect_stdout(printed):
            run_mot_challenge(line + ["--OUTPUT_FOLDER", f"{work}/{case}/te"])
        out = subprocess.run([bin, "eval", *line, "--OUTPUT_FOLDER", f"{work}/{case}/footing"], capture_output=True, text=True)
        if out.returncode != 0:
            sys.exit(f"FAIL: footing refuses TrackEval's command line ({case}): {out.stderr.strip()}")
        for name in trackers:
            for file in ["pedestrian_summary.txt", "pedestrian_detailed.csv"]:
                te, ft = (open(os.path.join(work, case, who, name, sub, file), "rb").read() for who in ("te", "footing"))
                if te != ft:
                    sys.exit(f"FAIL: {case}: {name}/{sub}/{file} differs from TrackEval's")
        theirs, ours = table_blocks(printed.getvalue()), table_blocks(out.stdout)
        if theirs != ours or not theirs:
            sys.exit(f"FAIL: {case}: printed tables differ:\n{theirs[:1]}\n{ours[:1]}")
        print(f"trackeval vs footing, TrackEval's command line pasted ({case}): result files byte-identical, "
              f"{len(theirs)} printed tables equal")


def main():
    bin, root, work = sys.argv[1], sys.argv[2], sys.argv[3]
    os.makedirs(work, exist_ok=True)
    seqmap = f"{work}/seqmap.txt"
    write(seqmap, ["name\n"] + [s + "\n" for s in SEQS])
    trackers = f"{work}/trackers"
    makers = {"bytetrack": None, "copies": copies, "half": half, "sparse": sparse, "negative": negative, "fractions": fractions}
    for seq in SEQS:
        rows = gt_rows(root, seq)
        for name, make in makers.items():
            rng = random.Random(f"{name}/{seq}")
            lines = bytetrack(bin, work, rows, rng) if make is None else make(rows, rng)
            write(f"{trackers}/MOT17-train/{name}/data/{seq}.txt", lines)
    names = list(makers)
    theirs, msgs = trackeval_results(f"{root}/gt/mot_challenge", trackers, names, seqmap, output_folder=f"{work}/te-files")
    out = subprocess.run([bin, "eval", "--gt-folder", f"{root}/gt/mot_challenge", "--trackers-folder", trackers,
                          "--benchmark", "MOT17", "--split", "train", "--seqmap", seqmap, "--json",
                          "--output-folder", f"{work}/footing-files"],
                         capture_output=True, text=True, check=True)
    ours = json.loads(out.stdout)
    failed = False
    for name in names:
        assert msgs[name] == "Success", f"TrackEval on {name}: {msgs[name]}"
        worst, fields, bad = 0.0, 0, []
        for seq, v in theirs[name].items():
            raw = ours[name]["COMBINED" if seq == "COMBINED_SEQ" else seq]["raw"]
            for field, d, mine, want in field_diffs(v["pedestrian"], raw):
                worst, fields = max(worst, d), fields + 1
                if d > 1e-9:
                    bad.append(f"  {seq} {field}: footing {mine[:3]}… TrackEval {want[:3]}…")
        comb = theirs[name]["COMBINED_SEQ"]["pedestrian"]
        print(f"trackeval vs footing MOT17/{name} ({len(SEQS)} sequences + COMBINED): HOTA {comb['HOTA']['HOTA'].mean():.6f} "
              f"MOTA {comb['CLEAR']['MOTA']:.6f} IDSW {int(comb['CLEAR']['IDSW'])}; {fields} fields, max |diff| {worst:.1e}")
        if bad:
            failed = True
            print("\n".join(bad[:20]))
    if failed:
        sys.exit("FAIL: footing eval differs from TrackEval on MOT17 with preprocessing")
    same_files(work, names)
    same_tables(bin, root, trackers, seqmap, "bytetrack")
    mot20_rule(bin, root, work)
    pasted_command_lines(bin, root, work)
    refusals(bin, root, work)


if __name__ == "__main__":
    main()
