//! Names from strangers' files are data, never paths: hostile sequence names taken from every
//! reader are imported and exported in every format, and no file appears outside the output
//! folder (the whole temporary root is walked before and after). Round trips keep the names.

use std::collections::BTreeSet;
use std::path::{Path, PathBuf};
use std::process::Command;

const HOSTILE: [&str; 8] = ["../../../x/PWNED", "/tmp/abs-PWNED", "..", "a\\..\\..\\PWNED", "CON", ".hidden/../../PWNED", "a:b*c?<d>|e", "name%2F..%2FPWNED"];

fn walk(root: &Path, out: &mut BTreeSet<PathBuf>) {
    for e in std::fs::read_dir(root).unwrap().flatten() {
        let p = e.path();
        if p.is_dir() && !e.file_type().unwrap().is_symlink() {
            walk(&p, out);
        }
        out.insert(p);
    }
}

fn footing(args: &[&str]) -> (i32, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_footing")).args(args).arg("--quiet").output().unwrap();
    (out.status.code().unwrap_or(-1), format!("{}{}", String::from_utf8_lossy(&out.stdout), String::from_utf8_lossy(&out.stderr)))
}

/// A project whose one sequence is called `name`, written by each reader in turn.
fn inputs(dir: &Path, name: &str) -> Vec<PathBuf> {
    let xml_name = name.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;");
    // MOT: seqinfo.ini's name.
    let mot = dir.join("mot_in");
    std::fs::create_dir_all(mot.join("gt")).unwrap();
    std::fs::write(mot.join("seqinfo.ini"), format!("[Sequence]\nname={name}\nseqLength=3\nimWidth=64\nimHeight=48\n")).unwrap();
    std::fs::write(mot.join("gt/gt.txt"), "1,1,1,1,10,10,1,1,1\n3,1,2,1,10,10,1,1,1\n").unwrap();
    // CVAT: the task's name.
    let cvat = dir.join("task.xml");
    std::fs::write(
        &cvat,
        format!("<annotations><version>1.1</version><meta><task><name>{xml_name}</name><size>3</size><original_size><width>64</width><height>48</height></original_size></task></meta><track id=\"0\" label=\"body\"><box frame=\"0\" keyframe=\"1\" outside=\"0\" occluded=\"0\" xtl=\"1\" ytl=\"1\" xbr=\"11\" ybr=\"11\"/></track></annotations>"),
    )
    .unwrap();
    // A project file written by someone else.
    let mut seq = footing::model::Sequence::new(name, 64, 48, 3, 25.0);
    let mut p = footing::model::Person::new(1);
    p.body = Some(footing::model::Track::new(vec![footing::model::Keyframe::new(0, footing::model::BBox::new(1.0, 1.0, 10.0, 10.0))]));
    seq.persons.push(p);
    let proj = dir.join("theirs.footing.json");
    footing::project::save(&footing::model::Dataset { name: name.into(), sequences: vec![seq] }, &proj).unwrap();
    vec![mot, cvat, proj]
}

#[test]
fn no_reader_and_no_writer_lets_a_name_write_outside_the_output_folder() {
    let tmp = tempfile::tempdir().unwrap();
    let root = tmp.path();
    for (i, name) in HOSTILE.iter().enumerate() {
        let case = root.join(format!("case{i}/deep/er"));
        std::fs::create_dir_all(&case).unwrap();
        for (j, input) in inputs(&case, name).into_iter().enumerate() {
            let project = if input.to_string_lossy().ends_with(".footing.json") {
                input.clone()
            } else {
                let project = case.join(format!("p{j}.footing.json"));
                let (code, out) = footing(&["import", input.to_str().unwrap(), "-o", project.to_str().unwrap()]);
                assert_eq!(code, 0, "{name:?} via {}: {out}", input.display());
                project
            };
            let ds = footing::project::load(&project).unwrap();
            assert_eq!(ds.sequences[0].name, *name, "the reader keeps the name as data");
            let out_dir = case.join(format!("out{j}"));
            let mut before = BTreeSet::new();
            walk(root, &mut before);
            for (fmt, target) in [("mot", out_dir.join("mot")), ("cvat-video", out_dir.join("video")), ("cvat-images", out_dir.join("images"))] {
                let mut args = vec!["export", project.to_str().unwrap(), "--format", fmt, "-o", target.to_str().unwrap()];
                if fmt == "mot" {
                    args.extend(["--bench", name]);
                }
                let (code, out) = footing(&args);
                assert_eq!(code, 0, "{name:?} {fmt}: {out}");
            }
            let mut after = BTreeSet::new();
            walk(root, &mut after);
            for new in after.difference(&before) {
                assert!(new.starts_with(&out_dir), "{name:?}: {} was written outside {}", new.display(), out_dir.display());
            }
            assert!(!Path::new("/tmp/abs-PWNED").exists());
            // The MOT export reads back with the original name (seqinfo.ini keeps it).
            let back = case.join(format!("back{j}.footing.json"));
            let mot_out = out_dir.join("mot");
            let (code, out) = footing(&["import", mot_out.to_str().unwrap(), "-o", back.to_str().unwrap()]);
            assert_eq!(code, 0, "{out}");
            assert_eq!(footing::project::load(&back).unwrap().sequences[0].name, *name);
        }
    }
}

#[test]
fn a_newline_in_a_name_cannot_add_keys_to_seqinfo() {
    let tmp = tempfile::tempdir().unwrap();
    let seq = footing::model::Sequence::new("s\nimDir=../../etc\nseqLength=99", 64, 48, 3, 25.0);
    let ds = footing::model::Dataset { name: "d".into(), sequences: vec![seq] };
    footing::formats::export(&ds, footing::formats::ExportFormat::Mot, &tmp.path().join("o"), "b").unwrap();
    let seqmap = std::fs::read_to_string(tmp.path().join("o/seqmaps/b-body.txt")).unwrap();
    assert_eq!(seqmap.lines().count(), 2, "{seqmap}");
    let folder = seqmap.lines().nth(1).unwrap();
    let ini = std::fs::read_to_string(tmp.path().join("o/b-body").join(folder).join("seqinfo.ini")).unwrap();
    assert_eq!(ini.lines().filter(|l| l.starts_with("seqLength=")).count(), 1, "{ini}");
    assert!(ini.contains("imDir=img1"), "{ini}");
}

#[test]
fn an_existing_output_folder_keeps_files_that_are_not_footings() {
    // The rule: an export writes only its own files (overwriting those of the same names) and
    // never removes or follows anything else in the folder.
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("o");
    std::fs::create_dir_all(&out).unwrap();
    std::fs::write(out.join("notes.txt"), "mine").unwrap();
    let seq = footing::model::Sequence::new("s", 64, 48, 3, 25.0);
    let ds = footing::model::Dataset { name: "d".into(), sequences: vec![seq] };
    footing::formats::export(&ds, footing::formats::ExportFormat::CvatVideo, &out, "b").unwrap();
    assert_eq!(std::fs::read_to_string(out.join("notes.txt")).unwrap(), "mine");
    assert!(out.join("s.xml").exists());
    #[cfg(unix)]
    {
        // A symlink planted in the folder where an export writes is refused, not followed.
        let elsewhere = tmp.path().join("elsewhere");
        std::fs::create_dir_all(&elsewhere).unwrap();
        std::os::unix::fs::symlink(&elsewhere, out.join("b-body")).unwrap();
        let err = footing::formats::export(&ds, footing::formats::ExportFormat::Mot, &out, "b").unwrap_err().to_string();
        assert!(err.contains("outside the output folder"), "{err}");
        assert_eq!(std::fs::read_dir(&elsewhere).unwrap().count(), 0);
    }
}
