//! Real files nobody on this project wrote (`../shared/outside`, see its README): CVAT exports
//! from CVAT, Datumaro and users, MOT15/MOT17 ground truth with TrackEval's own numbers. Each is
//! read in place (never copied here); without `../shared` the tests say they skipped.

use crate::common;

use std::path::{Path, PathBuf};
use std::process::Command;

use footing::formats::{self, ImportOptions, LabelMap, MotBenchmark};
use footing::model::Target;
use serde_json::Value;

fn outside(sub: &str, test: &str) -> Option<PathBuf> {
    common::reference::shared_with(&format!("outside/{sub}"), test).map(|d| d.join("outside").join(sub))
}

fn footing(args: &[&str]) -> (i32, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_footing")).args(args).arg("--quiet").output().unwrap();
    (out.status.code().unwrap_or(-1), String::from_utf8_lossy(&out.stdout).into(), String::from_utf8_lossy(&out.stderr).into())
}

/// (file, `--label` arguments, expected refusal) from scripts/outside_cvat.tsv.
fn cvat_cases() -> Vec<(String, Vec<String>, Option<String>)> {
    let tsv = std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("scripts/outside_cvat.tsv")).unwrap();
    tsv.lines()
        .filter(|l| !l.is_empty() && !l.starts_with('#'))
        .map(|l| {
            let mut cols = l.split('\t');
            let file = cols.next().unwrap().to_string();
            let args: Vec<String> = cols.next().unwrap_or("").split_whitespace().map(str::to_string).collect();
            (file, args, cols.next().map(str::to_string))
        })
        .collect()
}

fn label_map(args: &[String]) -> LabelMap {
    let values: Vec<String> = args.iter().filter(|a| *a != "--label").cloned().collect();
    LabelMap::from_args(&values).unwrap()
}

#[test]
fn every_real_cvat_file_imports_with_a_mapping_and_holds_the_independently_counted_boxes() {
    let Some(dir) = outside("cvat", "every_real_cvat_file_imports_with_a_mapping_and_holds_the_independently_counted_boxes") else { return };
    let python = Command::new("python3").arg("--version").output().is_ok();
    let mut listed = 0;
    for (file, args, refusal) in cvat_cases() {
        let path = dir.join(&file);
        listed += 1;
        // Without a mapping every one of them is refused, naming its labels and the arguments.
        let err = formats::import(&path, Target::Body).unwrap_err();
        assert!(err.unmapped.is_some() && err.message.contains("--label"), "{file}: {err}");
        let opts = ImportOptions { labels: label_map(&args), ..ImportOptions::new(Target::Body) };
        match (formats::import_with(&path, &opts), refusal) {
            (Err(e), Some(want)) => assert!(e.to_string().contains(&want), "{file}: {e}"),
            (Ok(_), Some(want)) => panic!("{file}: imported, expected «{want}»"),
            (Err(e), None) => panic!("{file}: {e}"),
            (Ok(imported), None) => {
                let ds = &imported.dataset;
                let boxes = |t: Target| ds.sequences.iter().flat_map(|s| &s.persons).filter_map(|p| p.track(t)).map(|t| t.present_frames()).sum::<u64>();
                let persons: usize = ds.sequences.iter().map(|s| s.persons.len()).sum();
                for s in &ds.sequences {
                    assert!(footing::edit::invariants::check_sequence(s).is_ok(), "{file}: {:?}", footing::edit::invariants::check_sequence(s));
                }
                if !python {
                    eprintln!("skipped the independent count of {file}: no python3");
                    continue;
                }
                let out =
                    Command::new("python3").arg(Path::new(env!("CARGO_MANIFEST_DIR")).join("scripts/cvat_count.py")).arg(&path).args(&args).output().unwrap();
                let theirs: Value = serde_json::from_slice(&out.stdout).unwrap_or_else(|e| panic!("{file}: {e}: {}", String::from_utf8_lossy(&out.stderr)));
                assert_eq!(boxes(Target::Body), theirs["body"].as_u64().unwrap(), "{file}: body boxes");
                assert_eq!(boxes(Target::Face), theirs["face"].as_u64().unwrap(), "{file}: face boxes");
                assert_eq!(persons as u64, theirs["persons"].as_u64().unwrap(), "{file}: persons");
            }
        }
    }
    let files = std::fs::read_dir(&dir).unwrap().filter(|e| e.as_ref().unwrap().path().extension().is_some_and(|x| x == "xml")).count();
    assert_eq!(listed, files, "every real CVAT file has a mapping in scripts/outside_cvat.tsv");
}

#[test]
fn mot15_ground_truth_and_minimal_seqinfo_import_as_trackeval_reads_them() {
    let Some(dir) = outside("mot", "mot15_ground_truth_and_minimal_seqinfo_import_as_trackeval_reads_them") else { return };
    let opts = ImportOptions::new(Target::Body);
    let st = formats::import_with(&dir.join("TUD-seqinfo-minimal/TUD-Stadtmitte"), &opts).unwrap();
    let seq = &st.dataset.sequences[0];
    assert_eq!((seq.persons.len(), seq.box_count(), seq.frame_count), (10, 1156, 179));
    assert!(st.notes.iter().any(|n| n.contains("MOT15")), "{:?}", st.notes);
    assert!(st.notes.iter().any(|n| n.contains("no frameRate")), "{:?}", st.notes);
    // Forcing MOT17's rule reads columns 8–10 as class: nothing is pedestrian, so it is refused.
    let forced = ImportOptions { mot_benchmark: Some(MotBenchmark::Mot17), ..opts.clone() };
    let err = formats::import_with(&dir.join("TUD-seqinfo-minimal/TUD-Stadtmitte"), &forced).unwrap_err().to_string();
    assert!(err.contains("0 boxes imported from 1156 rows") && err.contains("--mot-benchmark MOT15"), "{err}");
    // `#` comment lines; class 2 rows left out as TrackEval's MOT17 rule does.
    let c = formats::import_with(&dir.join("comment-lines"), &opts).unwrap();
    assert_eq!(c.dataset.sequences[0].box_count(), 5, "{:?}", c.notes);
    // A Datumaro sequence folder without seqinfo.ini: its one row is of class 3 and has no id.
    let err = formats::import_with(&dir.join("datumaro/mot_seq"), &opts).unwrap_err().to_string();
    assert!(err.contains("0 boxes imported") && err.contains("class 3: 1"), "{err}");
    let empty = ImportOptions { allow_empty: true, ..opts };
    let d = formats::import_with(&dir.join("datumaro/mot_seq"), &empty).unwrap();
    assert_eq!(d.dataset.sequences[0].name, "mot_seq");
}

#[test]
fn eval_equals_trackeval_on_real_mot17_in_its_own_folder_layout() {
    let Some(dir) = outside("mot/MOT17-MPNTrack", "eval_equals_trackeval_on_real_mot17_in_its_own_folder_layout") else { return };
    let gt = dir.join("gt/mot_challenge");
    let tr = dir.join("trackers/mot_challenge");
    let (code, out, err) = footing(&[
        "eval",
        "--gt-folder",
        gt.to_str().unwrap(),
        "--trackers-folder",
        tr.to_str().unwrap(),
        "--benchmark",
        "MOT17",
        "--split",
        "train",
        "--json",
    ]);
    assert_eq!(code, 0, "{err}");
    let ours: Value = serde_json::from_str(&out).unwrap();
    let theirs: Value = serde_json::from_slice(&std::fs::read(dir.join("trackeval_1.3.0_MPNTrack.json")).unwrap()).unwrap();
    let mut fields = 0;
    for (seq, want) in theirs.as_object().unwrap() {
        let raw = &ours["MPNTrack"][if seq == "COMBINED_SEQ" { "COMBINED" } else { seq }]["raw"];
        for (k, v) in want.as_object().unwrap() {
            let got = ["HOTA", "CLEAR", "Identity"].iter().map(|m| &raw[m][k]).find(|x| !x.is_null()).unwrap_or_else(|| panic!("{seq}: no {k}"));
            let got = match got {
                Value::Array(xs) => xs.iter().map(|x| x.as_f64().unwrap()).sum::<f64>() / xs.len() as f64,
                x => x.as_f64().unwrap(),
            };
            assert!((got - v.as_f64().unwrap()).abs() <= 1e-9, "{seq} {k}: footing {got}, TrackEval {v}");
            fields += 1;
        }
    }
    assert!(fields > 900, "{fields}");
    // The printed tables are TrackEval's: its header and COMBINED row shape.
    let (code, out, _) =
        footing(&["eval", "--gt-folder", gt.to_str().unwrap(), "--trackers-folder", tr.to_str().unwrap(), "--benchmark", "MOT17", "--split", "train"]);
    assert_eq!(code, 0);
    assert!(out.contains("HOTA: MPNTrack-pedestrian") && out.contains("Count: MPNTrack-pedestrian") && out.contains("\nCOMBINED "), "{out}");
    // A tracker folder without a sequence's file fails as TrackEval does, naming it.
    let tmp = tempfile::tempdir().unwrap();
    let broken = tmp.path().join("MOT17-train/X/data");
    std::fs::create_dir_all(&broken).unwrap();
    let (code, _, err) =
        footing(&["eval", "--gt-folder", gt.to_str().unwrap(), "--trackers-folder", tmp.path().to_str().unwrap(), "--benchmark", "MOT17", "--split", "train"]);
    assert_eq!(code, 2);
    assert!(err.contains("Tracker file not found: X/data/MOT17-02-DPM.txt"), "{err}");
}

/// `footing compare` of MOT17-02-SDP's ground truth (imported by the MOT17 rule) and MPNTrack's
/// results imported as a project scores B against A with the numbers `footing eval` gives that
/// pair (A exported as MOT, B's original file), and lists every ID switch as a disagreement.
#[test]
fn compare_of_mot17_gt_and_mpntrack_equals_eval_of_the_pair() {
    let Some(dir) = outside("mot/MOT17-MPNTrack", "compare_of_mot17_gt_and_mpntrack_equals_eval_of_the_pair") else { return };
    let gt = dir.join("gt/mot_challenge/MOT17-train/MOT17-02-SDP");
    let results = dir.join("trackers/mot_challenge/MOT17-train/MPNTrack/data/MOT17-02-SDP.txt");
    let tmp = tempfile::tempdir().unwrap();
    let (a, b) = (tmp.path().join("a.footing.json"), tmp.path().join("b.footing.json"));
    let s = |p: &Path| p.to_str().unwrap().to_string();
    assert_eq!(footing(&["import", &s(&gt), "--mot-benchmark", "MOT17", "-o", &s(&a)]).0, 0);
    assert_eq!(footing(&["import", &s(&results), "--mot-benchmark", "MOT15", "-o", &s(&b)]).0, 0);
    let (code, out, err) = footing(&["compare", &s(&a), &s(&b), "--json"]);
    assert_eq!(code, 0, "{err}");
    let c: Value = serde_json::from_str(&out).unwrap();
    let body = &c["sequences"][0]["targets"][0];
    assert_eq!(body["target"], "body");
    let exported = tmp.path().join("a-mot");
    assert_eq!(footing(&["export", &s(&a), "--format", "mot", "-o", &s(&exported)]).0, 0);
    let a_gt = exported.join("footing-body/MOT17-02-SDP/gt/gt.txt");
    let (code, out, err) = footing(&["eval", &s(&a_gt), &s(&results), "--json"]);
    assert_eq!(code, 0, "{err}");
    let e: Value = serde_json::from_str(&out).unwrap();
    let summary = &e["MOT17-02-SDP"]["summary"];
    for (ours, theirs) in [("hota", "HOTA"), ("det_a", "DetA"), ("ass_a", "AssA"), ("idf1", "IDF1"), ("mota", "MOTA"), ("idsw", "IDSW")] {
        let (x, y) = (body[ours].as_f64().unwrap(), summary[theirs].as_f64().unwrap());
        assert!((x - y).abs() <= 1e-12, "{ours}: compare {x}, eval {y}");
    }
    // Each ID switch is in one disagreement (a swap holds two).
    let listed: usize = body["disagreements"].as_array().unwrap().iter().map(|d| d["a_persons"].as_array().unwrap().len()).sum();
    assert_eq!(listed as f64, summary["IDSW"].as_f64().unwrap());
    let only_a: u64 = body["only_a"].as_array().unwrap().iter().map(|o| o["boxes"].as_u64().unwrap()).sum();
    assert_eq!(only_a + body["iou"]["matched"].as_u64().unwrap(), body["boxes_a"].as_u64().unwrap());
}

#[test]
fn the_folder_mode_reads_footings_own_exports() {
    let dir = tempfile::tempdir().unwrap();
    let d = |p: &str| dir.path().join(p).to_string_lossy().into_owned();
    let (code, _, err) = footing(&["generate", "-o", &d("g.footing.json"), "--sequences", "2", "--frames", "200", "--persons", "3", "--seed", "5"]);
    assert_eq!(code, 0, "{err}");
    let (code, _, err) = footing(&["export", &d("g.footing.json"), "--format", "mot", "-o", &d("out")]);
    assert_eq!(code, 0, "{err}");
    // The GT itself as a tracker's results: TrackEval's layout under a trackers folder.
    let seqs: Vec<String> = std::fs::read_to_string(d("out/seqmaps/footing-body.txt")).unwrap().lines().skip(1).map(str::to_string).collect();
    assert_eq!(seqs.len(), 2);
    for s in &seqs {
        let data = dir.path().join("trackers/footing-body/self/data");
        std::fs::create_dir_all(&data).unwrap();
        std::fs::copy(dir.path().join(format!("out/footing-body/{s}/gt/gt.txt")), data.join(format!("{s}.txt"))).unwrap();
    }
    let (code, out, err) =
        footing(&["eval", "--gt-folder", &d("out"), "--trackers-folder", &d("trackers"), "--benchmark", "footing", "--split", "body", "--json"]);
    assert_eq!(code, 0, "{err}");
    let v: Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["self"]["COMBINED"]["summary"]["HOTA"].as_f64(), Some(1.0));
    assert_eq!(v["self"].as_object().unwrap().len(), 3, "two sequences and COMBINED");
}

/// OpenCV's AVI (H.264, packets without pts) and a 1080p MP4 with an audio track: they open with
/// the right frame counts, and their proxies hold frame n at n (each proxy frame is close to the
/// decoded original, and closer to it than to its neighbours).
#[test]
fn real_videos_open_and_their_proxies_keep_frame_order() {
    let Some(dir) = common::reference::shared_with("outside/video/vtest_480x360.avi", "real_videos_open_and_their_proxies_keep_frame_order") else { return };
    footing::setup::ensure_ffmpeg(false).unwrap();
    use footing::media::FrameSource;
    for (name, frames, size) in [("vtest_480x360.avi", 795, (480, 360)), ("pedestrians_1080p.mp4", 96, (1920, 1080))] {
        let path = dir.join("outside/video").join(name);
        let v = footing::media::Video::open(&path).unwrap();
        assert_eq!((v.len(), v.size()), (frames, size), "{name}");
        let p = footing::media::proxy::build(&path, v.len(), v.fps(), &Default::default(), &std::sync::atomic::AtomicBool::new(false), |_, _| {}).unwrap();
        assert_eq!(p.len(), frames, "{name}");
        let diff = |a: &image::RgbImage, b: &image::RgbImage| -> f64 {
            a.as_raw().iter().zip(b.as_raw()).map(|(x, y)| f64::from(x.abs_diff(*y))).sum::<f64>() / a.as_raw().len() as f64
        };
        for k in [1, frames / 3, frames / 2, frames - 2] {
            let (here, prev, next) = (v.frame(k).unwrap(), v.frame(k - 1).unwrap(), v.frame(k + 1).unwrap());
            let px = p.frame(k).unwrap();
            let d = diff(&px, &here);
            assert!(d < 6.0, "{name} frame {k}: proxy differs by {d:.2} levels");
            assert!(d < diff(&px, &prev) && d < diff(&px, &next), "{name} frame {k}: the proxy frame is nearer a neighbour");
        }
    }
}
