//! The `footing` binary end to end: import → validate → export → eval, and exit codes 0/1/2.

use crate::common;
use crate::need;

use std::process::Command;

/// `text` as the file `p` below `root`, its folders made.
fn write_below(root: &std::path::Path, p: &str, text: &str) {
    let path = root.join(p);
    std::fs::create_dir_all(path.parent().unwrap()).unwrap();
    std::fs::write(path, text).unwrap();
}

fn footing(args: &[&str]) -> (i32, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_footing")).args(args).arg("--quiet").output().unwrap();
    (out.status.code().unwrap_or(-1), String::from_utf8_lossy(&out.stdout).into(), String::from_utf8_lossy(&out.stderr).into())
}

#[test]
fn import_export_and_evaluate_the_exported_ground_truth_against_itself() {
    let dir = tempfile::tempdir().unwrap();
    let d = |p: &str| dir.path().join(p).to_string_lossy().into_owned();
    let gt = need!(common::reference::tud_with("gt.txt", "import_export_and_evaluate_the_exported_ground_truth_against_itself"));
    let (code, out, err) = footing(&["import", gt.to_str().unwrap(), "-o", &d("p.footing.json")]);
    assert_eq!(code, 0, "{out}{err}");
    assert!(out.contains("8 persons"), "{out}");
    let (code, out, _) = footing(&["info", &d("p.footing.json")]);
    assert_eq!(code, 0);
    assert!(out.contains("gt") && out.contains("71"), "{out}");
    let (code, out, err) = footing(&["export", &d("p.footing.json"), "--format", "mot", "-o", &d("mot")]);
    assert_eq!(code, 0, "{out}{err}");
    let exported = d("mot/footing-body/gt/gt/gt.txt");
    let (code, out, err) = footing(&["eval", &exported, &exported, "--json"]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["COMBINED"]["summary"]["HOTA"].as_f64(), Some(1.0));
    assert_eq!(v["COMBINED"]["summary"]["IDSW"].as_i64(), Some(0));
    assert_eq!(v["COMBINED"]["summary"]["GT_Dets"].as_i64(), Some(359));
    for fmt in ["cvat-video", "cvat-images"] {
        let (code, _, err) = footing(&["export", &d("p.footing.json"), "--format", fmt, "-o", &d(fmt)]);
        assert_eq!(code, 0, "{err}");
    }
    let (code, out, err) = footing(&["import", &d("cvat-video/gt.xml"), "-o", &d("back.footing.json")]);
    assert_eq!(code, 0, "{out}{err}");
    assert!(out.contains("CvatVideo") && out.contains("8 persons"), "{out}");
}

#[test]
fn validate_exits_1_on_findings_and_2_on_errors() {
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("g.footing.json");
    footing::project::save(&common::generated(200, 4, 4), &p).unwrap();
    let (code, out, _) = footing(&["validate", p.to_str().unwrap(), "--json"]);
    assert_eq!(code, 1, "generated data has long interpolations and off-image boxes: {out}");
    let findings: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert!(!findings.as_array().unwrap().is_empty());
    let (code, _, err) = footing(&["validate", "/nonexistent.footing.json"]);
    assert_eq!(code, 2);
    assert!(err.contains("/nonexistent.footing.json"), "{err}");
}

#[test]
fn a_failed_import_does_not_touch_the_output() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("keep.footing.json");
    std::fs::write(&out, b"precious").unwrap();
    let bad = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/malformed/mot_letters.txt");
    let (code, _, err) = footing(&["import", bad.to_str().unwrap(), "-o", out.to_str().unwrap()]);
    assert_eq!(code, 2);
    assert!(err.contains("mot_letters.txt:2:5"), "{err}");
    assert_eq!(std::fs::read(&out).unwrap(), b"precious");
}

#[test]
fn track_reproduces_the_official_bytetrack_file() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("bt.txt");
    let dets = need!(common::reference::tud_with("dets_jitter.txt", "track_reproduces_the_official_bytetrack_file"));
    let (code, _, err) = footing(&["track", dets.to_str().unwrap(), "-o", out.to_str().unwrap(), "--buffer", "30"]);
    assert_eq!(code, 0, "{err}");
    let ours = footing::formats::mot::MotReader::footing().read::<footing::formats::mot::MotRow>(&out).unwrap();
    let official = footing::formats::mot::MotReader::footing()
        .read::<footing::formats::mot::MotRow>(&need!(common::reference::tud_with(
            "official/bt_TUD-Campus_jitter_buf30.txt",
            "track_reproduces_the_official_bytetrack_file"
        )))
        .unwrap();
    assert_eq!(ours.len(), official.len());
    assert!(ours.iter().zip(&official).all(|(a, b)| a.id == b.id && (a.bbox.x - b.bbox.x).abs() < 1e-6));
}

#[test]
fn suggest_adds_failure_tags_once_and_grid_attributes_switches_to_them() {
    let dir = tempfile::tempdir().unwrap();
    let sample = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("sample_data/sample.footing.json");
    let out = dir.path().join("tagged.footing.json");
    let (code, text, err) = footing(&["suggest", sample.to_str().unwrap(), "--json"]);
    assert_eq!(code, 0, "{err}");
    let rows: Vec<serde_json::Value> = serde_json::from_str(&text).unwrap();
    assert!(!rows.is_empty());
    assert!(rows.iter().all(|r| r["sequence"] == "sample" && r["note"].as_str().is_some_and(|n| !n.is_empty())));
    let (code, _, err) = footing(&["suggest", sample.to_str().unwrap(), "--apply", "-o", out.to_str().unwrap()]);
    assert_eq!(code, 0, "{err}");
    let before = footing::project::load(&sample).unwrap().sequences[0].tags.len();
    let after = footing::project::load(&out).unwrap().sequences[0].tags.len();
    assert_eq!(after, before + rows.len());
    let (_, text, _) = footing(&["suggest", out.to_str().unwrap(), "--json"]);
    assert_eq!(text.trim(), "[]", "applied suggestions are not suggested again");

    // Every switch of every configuration is counted once in `total`, and the categories only
    // count switches inside tags.
    let (code, text, err) = footing(&["grid", out.to_str().unwrap(), "--json"]);
    assert_eq!(code, 0, "{err}");
    let cells: Vec<serde_json::Value> = serde_json::from_str(&text).unwrap();
    for c in &cells {
        let f = &c["failures"];
        assert_eq!(f["total"], c["combined"]["summary"]["IDSW"], "{}", c["name"]);
        let tagged = f["total"].as_u64().unwrap() - f["untagged"].as_u64().unwrap();
        let max = f["by_category"].as_object().unwrap().values().map(|v| v.as_u64().unwrap()).max().unwrap_or(0);
        assert!(max <= tagged, "{}", c["name"]);
    }
    let face = cells.iter().find(|c| c["name"] == "F-GT-BT-30").unwrap();
    assert!(face["failures"]["total"].as_u64().unwrap() > 0);
    assert_eq!(face["failures"]["untagged"], 0, "the sample's face switches all happen inside its tagged events");
}

#[test]
fn track_runs_botfacesort_as_the_official_code_with_shot_changes_from_the_media() {
    let Some(emb) =
        common::reference::tud_with("emb/TUD-Campus_gaps_emb32.txt", "track_runs_botfacesort_as_the_official_code_with_shot_changes_from_the_media")
    else {
        return;
    };
    let official = need!(common::reference::tud_with("botfacesort/bfs_TUD-Campus_gaps_ungated_buf30.txt", "track_runs_botfacesort"));
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("bfs.txt");
    let e = emb.to_str().unwrap();
    let (code, _, err) = footing(&["track", e, "--emb-file", e, "--tracker", "botfacesort", "--buffer", "30", "--no-gating", "-o", out.to_str().unwrap()]);
    assert_eq!(code, 0, "{err}");
    let ours = footing::formats::mot::MotReader::footing().read::<footing::formats::mot::MotRow>(&out).unwrap();
    let theirs = footing::formats::mot::MotReader::footing().read::<footing::formats::mot::MotRow>(&official).unwrap();
    assert_eq!(ours.len(), theirs.len());
    assert!(ours.iter().zip(&theirs).all(|(a, b)| a.frame == b.frame && a.id == b.id && (a.bbox.x - b.bbox.x).abs() < 1e-6));
    // Shot changes read off a video with none (the sample scene is one shot) change nothing;
    // a file naming frame 20 as a cut makes that frame appearance-only.
    footing::setup::ensure_ffmpeg(false).unwrap();
    let video = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("sample_data/sample.mp4");
    let bfs = |extra: &[&str], out: &std::path::Path| {
        let mut args = vec!["track", e, "--emb-file", e, "--tracker", "botfacesort", "--no-gating"];
        args.extend_from_slice(extra);
        args.extend(["-o", out.to_str().unwrap()]);
        footing(&args)
    };
    let auto = dir.path().join("auto.txt");
    let (code, _, err) = bfs(&["--shot-changes", "auto", "--media", video.to_str().unwrap()], &auto);
    assert_eq!(code, 0, "{err}");
    assert_eq!(std::fs::read(&auto).unwrap(), std::fs::read(&out).unwrap());
    let cuts = dir.path().join("cuts.txt");
    std::fs::write(&cuts, "# a cut\n20\n").unwrap();
    let cut = dir.path().join("cut.txt");
    let (code, _, err) = bfs(&["--shot-changes", cuts.to_str().unwrap()], &cut);
    assert_eq!(code, 0, "{err}");
    assert_ne!(std::fs::read(&cut).unwrap(), std::fs::read(&out).unwrap(), "frame 20 restarts the filters of its matched tracks");
    let (code, _, err) = footing(&["track", e, "--tracker", "bytetrack", "--shot-changes", "auto", "-o", cut.to_str().unwrap()]);
    assert_eq!(code, 2);
    assert!(err.contains("BoT-FaceSORT"), "{err}");
}

/// The folder mode writes TrackEval's two result files per tracker with `--output-folder`
/// (their contents are compared with TrackEval's own in the outside checks), and never outside
/// that folder whatever `--tracker` says.
#[test]
fn eval_writes_trackevals_result_files_only_below_the_output_folder() {
    let dir = tempfile::tempdir().unwrap();
    let root = dir.path();
    let seq = root.join("gt/MOT17-train/SEQ-01");
    std::fs::create_dir_all(seq.join("gt")).unwrap();
    std::fs::write(seq.join("seqinfo.ini"), "[Sequence]\nname=SEQ-01\nseqLength=3\n").unwrap();
    std::fs::write(seq.join("gt/gt.txt"), "1,1,10,10,20,40,1,1,1\n2,1,12,10,20,40,1,1,1\n3,1,14,10,20,40,1,1,1\n").unwrap();
    std::fs::create_dir_all(root.join("gt/seqmaps")).unwrap();
    std::fs::write(root.join("gt/seqmaps/MOT17-train.txt"), "name\nSEQ-01\n").unwrap();
    let results = "1,5,10,10,20,40,1,-1,-1,-1\n2,5,12,10,20,40,1,-1,-1,-1\n3,6,14,10,20,40,1,-1,-1,-1\n";
    for data in ["trackers/MOT17-train/T/data", "trackers/x/data"] {
        std::fs::create_dir_all(root.join(data)).unwrap();
        std::fs::write(root.join(data).join("SEQ-01.txt"), results).unwrap();
    }
    let s = |p: &str| root.join(p).to_string_lossy().into_owned();
    let args = |tracker: &str| {
        let (gt, trackers, out) = (s("gt"), s("trackers"), s("out"));
        footing(&["eval", "--gt-folder", &gt, "--trackers-folder", &trackers, "--tracker", tracker, "--output-folder", &out, "--json"])
    };
    let (code, _, err) = args("T");
    assert_eq!(code, 0, "{err}");
    let summary = std::fs::read_to_string(root.join("out/T/pedestrian_summary.txt")).unwrap();
    let lines: Vec<&str> = summary.split_terminator("\r\n").collect();
    assert_eq!(lines.len(), 2, "{summary:?}");
    assert!(lines[0].starts_with("HOTA DetA AssA") && lines[0].ends_with("Dets GT_Dets IDs GT_IDs"), "{}", lines[0]);
    // One switch (5 → 6), all boxes matched: MOTA 66.667 %, IDSW 1, 3 GT boxes.
    let value = |name: &str| lines[1].split(' ').nth(lines[0].split(' ').position(|f| f == name).unwrap()).unwrap();
    assert_eq!((value("MOTA"), value("IDSW"), value("GT_Dets")), ("66.667", "1", "3"));
    let detailed = std::fs::read_to_string(root.join("out/T/pedestrian_detailed.csv")).unwrap();
    let rows: Vec<&str> = detailed.split_terminator("\r\n").collect();
    assert_eq!(rows.len(), 3);
    assert_eq!(rows[0].split(',').count(), 276);
    assert!(rows[0].starts_with("seq,HOTA(0),LocA(0),HOTALocA(0),HOTA___5,") && rows[1].starts_with("SEQ-01,") && rows[2].starts_with("COMBINED,"));
    // A name that evaluates (T/../../x is trackers/x) but would write outside the output folder.
    let (code, _, err) = args("T/../../x");
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("leaves") && err.contains("no result files are written"), "{err}");
    assert!(!root.join("x").exists() && !root.join("out/../x").exists());
}

/// TrackEval's own command line, pasted: its option names, a flat layout (DanceTrack's
/// `--SKIP_SPLIT_FOL True --TRACKER_SUB_FOLDER ''`), METRICS choosing the tables and the result
/// files' columns, OUTPUT_SUB_FOLDER, display names and the settings that change only its
/// console. The same numbers as the MOTChallenge layout read the usual way.
#[test]
fn eval_takes_trackevals_command_line_and_flat_layouts() {
    let dir = tempfile::tempdir().unwrap();
    let root = dir.path();
    let w = |p: &str, text: &str| write_below(root, p, text);
    let gt = "1,1,10,10,20,40,1,1,1\n2,1,12,10,20,40,1,1,1\n3,1,14,10,20,40,1,1,1\n1,2,50,10,20,40,1,7,1\n";
    let results = "1,5,10,10,20,40,1,-1,-1,-1\n2,5,12,10,20,40,1,-1,-1,-1\n3,6,14,10,20,40,1,-1,-1,-1\n1,9,50,10,20,40,1,-1,-1,-1\n";
    let ini = "[Sequence]\nname=S1\nseqLength=3\n";
    for (gt_dir, tracker_file) in [("std/gt/MOT17-train/S1", "std/trackers/MOT17-train/T/data/S1.txt"), ("flat/val/S1", "flat/out/T/S1.txt")] {
        w(&format!("{gt_dir}/gt/gt.txt"), gt);
        w(&format!("{gt_dir}/seqinfo.ini"), ini);
        w(tracker_file, results);
    }
    w("std/gt/seqmaps/MOT17-train.txt", "name\nS1\n");
    w("flat/val_seqmap.txt", "name\nS1\n");
    let s = |p: &str| root.join(p).to_string_lossy().into_owned();
    let (code, usual, err) = footing(&["eval", "--gt-folder", &s("std/gt"), "--trackers-folder", &s("std/trackers"), "--json"]);
    assert_eq!(code, 0, "{err}");
    let (flat_gt, flat_tr, seqmap, out) = (s("flat/val"), s("flat/out"), s("flat/val_seqmap.txt"), s("flat/results"));
    let pasted = |extra: &[&str]| {
        let mut args = vec!["eval", "--GT_FOLDER", &flat_gt, "--TRACKERS_FOLDER", &flat_tr, "--BENCHMARK", "MOT17", "--SPLIT_TO_EVAL", "val"];
        args.extend_from_slice(&["--SKIP_SPLIT_FOL", "True", "--TRACKER_SUB_FOLDER", "", "--SEQMAP_FILE", &seqmap, "--TRACKERS_TO_EVAL", "T"]);
        args.extend_from_slice(&["--USE_PARALLEL", "False", "--NUM_PARALLEL_CORES", "1", "--PLOT_CURVES", "False", "--CLASSES_TO_EVAL", "pedestrian"]);
        args.extend_from_slice(extra);
        footing(&args)
    };
    let (code, json, err) = pasted(&["--json"]);
    assert_eq!(code, 0, "{err}");
    assert_eq!(json, usual, "the flat layout reads the same files");
    // SEQ_INFO names the sequences instead of a seqmap (lengths from their seqinfo.ini).
    let (code, by_name, err) = footing(&[
        "eval",
        "--GT_FOLDER",
        &flat_gt,
        "--TRACKERS_FOLDER",
        &flat_tr,
        "--SKIP_SPLIT_FOL",
        "True",
        "--TRACKER_SUB_FOLDER",
        "",
        "--SEQ_INFO",
        "S1",
        "--TRACKERS_TO_EVAL",
        "T",
        "--json",
    ]);
    assert_eq!((code, by_name), (0, usual.clone()), "{err}");
    // The class-7 row is a distractor: its match is removed (Dets 3, not 4); without TrackEval's
    // preprocessing it is a person to find like any other.
    let v: serde_json::Value = serde_json::from_str(&json).unwrap();
    assert_eq!(v["T"]["COMBINED"]["raw"]["Count"]["Dets"], 3);
    let (_, raw, err) = pasted(&["--DO_PREPROC", "False", "--json"]);
    let v: serde_json::Value = serde_json::from_str(&raw).unwrap_or_else(|e| panic!("{e}: {err}"));
    assert_eq!((v["T"]["COMBINED"]["raw"]["Count"]["Dets"].clone(), v["T"]["COMBINED"]["raw"]["Count"]["GT_Dets"].clone()), (4.into(), 4.into()));
    // METRICS picks the tables and the result files' columns (Count always), in TrackEval's order.
    let (code, tables, err) = pasted(&[
        "--METRICS",
        "Identity",
        "HOTA",
        "--TRACKER_DISPLAY_NAMES",
        "Ours",
        "--OUTPUT_FOLDER",
        &out,
        "--OUTPUT_SUB_FOLDER",
        "eval",
        "--OUTPUT_DETAILED",
        "False",
    ]);
    assert_eq!(code, 0, "{err}");
    let heads: Vec<&str> = tables.lines().filter(|l| l.contains("-pedestrian")).map(|l| l.split_whitespace().next().unwrap()).collect();
    assert_eq!(heads, ["HOTA:", "Identity:", "Count:"], "{tables}");
    assert!(tables.contains("HOTA: Ours-pedestrian"), "{tables}");
    let summary = std::fs::read_to_string(root.join("flat/results/T/eval/pedestrian_summary.txt")).unwrap();
    assert!(summary.starts_with("HOTA DetA") && summary.contains("HOTALocA(0) IDF1 IDR") && !summary.contains("MOTA"), "{summary}");
    assert!(!root.join("flat/results/T/eval/pedestrian_detailed.csv").exists(), "OUTPUT_DETAILED False");
    // VACE by name: its table (SFDA, ATA) and its fields in the JSON. One GT track on 3 frames,
    // tracker ids 5 (frames 1–2) and 6 (frame 3) over it; ids 9 and 2 on the distractor-free
    // second person's frame 1: STDA = max temporal IoU matching = 2/3 + 1/1 (GT 2 with id 9).
    let (code, tables, err) = pasted(&["--METRICS", "VACE"]);
    assert_eq!(code, 0, "{err}");
    let heads: Vec<&str> = tables.lines().filter(|l| l.contains("-pedestrian")).map(|l| l.split_whitespace().next().unwrap()).collect();
    assert_eq!(heads, ["VACE:", "Count:"], "{tables}");
    let (_, raw, _) = pasted(&["--METRICS", "VACE", "--DO_PREPROC", "False", "--json"]);
    let v: serde_json::Value = serde_json::from_str(&raw).unwrap();
    let vace = &v["T"]["COMBINED"]["raw"]["VACE"];
    assert_eq!((vace["VACE_IDs"].as_i64(), vace["VACE_GT_IDs"].as_i64(), vace["num_non_empty_timesteps"].as_i64()), (Some(3), Some(2), Some(3)));
    assert!((vace["STDA"].as_f64().unwrap() - (2.0 / 3.0 + 1.0)).abs() < 1e-12, "{vace}");
    // PRINT_ONLY_COMBINED: each table's COMBINED row alone; PRINT_RESULTS False: no table.
    let (_, only, _) = pasted(&["--PRINT_ONLY_COMBINED", "True"]);
    assert!(only.contains("COMBINED") && !only.lines().any(|l| l.starts_with("S1 ")), "{only}");
    let (code, none, _) = pasted(&["--PRINT_RESULTS", "False"]);
    assert_eq!((code, none.trim()), (0, ""));
    // OUTPUT_EMPTY_CLASSES False: a tracker without a box gets no tables and no files.
    w("flat/out/E/S1.txt", "");
    let (empty_out, t_arg) = (s("flat/empty-results"), "E");
    let mut args = vec!["eval", "--GT_FOLDER", &flat_gt, "--TRACKERS_FOLDER", &flat_tr, "--SKIP_SPLIT_FOL", "True", "--TRACKER_SUB_FOLDER", ""];
    args.extend_from_slice(&["--SEQMAP_FILE", &seqmap, "--SPLIT_TO_EVAL", "val", "--TRACKERS_TO_EVAL", t_arg, "--OUTPUT_FOLDER", &empty_out]);
    let (code, shown, err) = footing(&args);
    assert_eq!(code, 0, "{err}");
    assert!(shown.contains("HOTA: E-pedestrian") && root.join("flat/empty-results/E/pedestrian_summary.txt").exists(), "{shown}");
    std::fs::remove_dir_all(root.join("flat/empty-results")).unwrap();
    args.extend_from_slice(&["--OUTPUT_EMPTY_CLASSES", "False"]);
    let (code, shown, err) = footing(&args);
    assert_eq!((code, shown.trim()), (0, ""), "{err}");
    assert!(!root.join("flat/empty-results/E").exists());
    // What TrackEval refuses, refused with its reason.
    for (extra, words) in [
        (&["--METRICS", "Foo"][..], "no metrics selected"),
        (&["--CLASSES_TO_EVAL", "car"][..], "only the pedestrian class"),
        (&["--THRESHOLD", "0.6"][..], "0.5, only"),
        (&["--SKIP_SPLIT_FOL", "yes"][..], "must be True or False"),
        (&["--TRACKER_DISPLAY_NAMES", "A", "B"][..], "do not match"),
        (&["--GT_LOC_FORMAT", "{gt_folder}/{name}.txt"][..], "\"{name}\""),
    ] {
        let (code, _, err) = pasted(extra);
        assert_eq!(code, 2, "{extra:?}: {err}");
        assert!(err.contains(words), "{extra:?}: {err}");
    }
}

/// TrackEval's README example, run where TrackEval's `data/` is: no folders given, its defaults
/// (`data/gt/mot_challenge`, `data/trackers/mot_challenge`) below the current folder. Elsewhere
/// the command says what it wants.
#[test]
fn eval_reads_trackevals_default_folders_from_where_it_runs() {
    let dir = tempfile::tempdir().unwrap();
    let root = dir.path();
    let w = |p: &str, text: &str| write_below(root, p, text);
    w("data/gt/mot_challenge/MOT17-train/S1/gt/gt.txt", "1,1,10,10,20,40,1,1,1\n2,1,12,10,20,40,1,1,1\n");
    w("data/gt/mot_challenge/MOT17-train/S1/seqinfo.ini", "[Sequence]\nname=S1\nseqLength=2\n");
    w("data/gt/mot_challenge/seqmaps/MOT17-train.txt", "name\nS1\n");
    w("data/trackers/mot_challenge/MOT17-train/MPNTrack/data/S1.txt", "1,3,10,10,20,40,1,-1,-1,-1\n2,3,12,10,20,40,1,-1,-1,-1\n");
    let readme = [
        "eval",
        "--BENCHMARK",
        "MOT17",
        "--SPLIT_TO_EVAL",
        "train",
        "--TRACKERS_TO_EVAL",
        "MPNTrack",
        "--METRICS",
        "HOTA",
        "CLEAR",
        "Identity",
        "VACE",
        "--USE_PARALLEL",
        "False",
        "--NUM_PARALLEL_CORES",
        "1",
    ];
    let run = |cwd: &std::path::Path| Command::new(env!("CARGO_BIN_EXE_footing")).args(readme).current_dir(cwd).output().unwrap();
    let out = run(root);
    let (stdout, stderr) = (String::from_utf8_lossy(&out.stdout), String::from_utf8_lossy(&out.stderr));
    assert!(out.status.success(), "{stderr}");
    for table in
        ["HOTA: MPNTrack-pedestrian", "CLEAR: MPNTrack-pedestrian", "Identity: MPNTrack-pedestrian", "VACE: MPNTrack-pedestrian", "Count: MPNTrack-pedestrian"]
    {
        assert!(stdout.contains(table), "{table}: {stdout}");
    }
    let elsewhere = tempfile::tempdir().unwrap();
    let out = run(elsewhere.path());
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2));
    assert!(stderr.contains("data/gt/mot_challenge") && stderr.contains("--gt-folder"), "{stderr}");
}

#[test]
fn join_lists_the_faces_in_a_bodys_head_and_apply_makes_them_one_person() {
    use footing::model::{BBox, Dataset, Keyframe, Person, Sequence, Track};
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("p.footing.json");
    let mut seq = Sequence::new("s", 640, 480, 40, 25.0);
    let track = |b: BBox| Track::new(vec![Keyframe::new(0, b), Keyframe::new(39, b)]);
    let (mut body, mut face, mut stranger) = (Person::new(1), Person::new(2), Person::new(3));
    body.body = Some(track(BBox::new(100.0, 100.0, 80.0, 200.0)));
    face.face = Some(track(BBox::new(125.0, 110.0, 30.0, 30.0)));
    stranger.face = Some(track(BBox::new(500.0, 110.0, 30.0, 30.0)));
    seq.persons.extend([body, face, stranger]);
    footing::project::save(&Dataset { name: "t".into(), sequences: vec![seq] }, &p).unwrap();
    let (code, out, err) = footing(&["join", p.to_str().unwrap()]);
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("P2's face into P1") && !out.contains("P3") && err.contains("1 join"), "{out}{err}");
    let (code, _, err) = footing(&["join", p.to_str().unwrap(), "--apply"]);
    assert_eq!(code, 0, "{err}");
    let s = &footing::project::load(&p).unwrap().sequences[0];
    assert!(s.person(2).is_none() && s.person(1).unwrap().face.is_some() && s.person(3).is_some(), "P2 joined P1; the stranger stays");
    assert_eq!(footing(&["join", p.to_str().unwrap(), "--min-share", "2"]).0, 2, "a share above 1 is refused");
}
