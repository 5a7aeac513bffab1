//! CVAT for images as Datumaro reads it: the frames are the `<image>` elements as listed,
//! grouped by (task, subset) — by subset where task ids do not separate them — with `<size>` a
//! hint, not a limit; an empty label name maps like any other; empty files and projects are
//! refused with a word on what they are. The property test checks the reader against a small
//! independent reader of the same rules, on generated files.

use std::collections::BTreeMap;
use std::path::Path;
use std::process::Command;

use footing::formats::{self, ImportOptions, LabelChoice, LabelMap};
use footing::model::{Dataset, Target};
use proptest::prelude::*;

fn footing(args: &[&str]) -> (i32, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_footing")).args(args).arg("--quiet").output().unwrap();
    (out.status.code().unwrap_or(-1), String::from_utf8_lossy(&out.stdout).into(), String::from_utf8_lossy(&out.stderr).into())
}

fn write(dir: &Path, name: &str, text: &str) -> std::path::PathBuf {
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p
}

fn mapped(pairs: &[(&str, LabelChoice)]) -> ImportOptions {
    let map = LabelMap(pairs.iter().map(|(l, c)| (l.to_string(), *c)).collect());
    ImportOptions { labels: map, ..ImportOptions::new(Target::Body) }
}

/// Every visible box: (sequence, frame, target, x, y, w, h) in hundredths of a pixel.
type BoxKey = (String, u32, Target, i64, i64, i64, i64);

fn boxes_of(ds: &Dataset) -> Vec<BoxKey> {
    let mut out = Vec::new();
    for s in &ds.sequences {
        for p in &s.persons {
            for t in Target::ALL {
                let Some(track) = p.track(t) else { continue };
                for k in track.keyframes.iter().filter(|k| !k.outside) {
                    let c = |v: f64| (v * 100.0).round() as i64;
                    out.push((s.name.clone(), k.frame, t, c(k.bbox.x), c(k.bbox.y), c(k.bbox.w), c(k.bbox.h)));
                }
            }
        }
    }
    out.sort();
    out
}

/// The shape Datumaro writes for CVAT for images: unlabelled boxes as `label=""` (or, by
/// hand, without the attribute: Datumaro reads both as unlabelled).
const EMPTY_LABELS: &str = r#"<?xml version="1.0" encoding="utf-8"?>
<annotations>
  <version>1.1</version>
  <meta><task><id></id><name>default</name><size>2</size><mode>annotation</mode><start_frame>0</start_frame><labels><label><name>person</name></label></labels></task></meta>
  <image id="0" name="a.jpg" width="640" height="480">
    <box label="" occluded="0" xtl="10.00" ytl="20.00" xbr="50.00" ybr="120.00" z_order="0"></box>
    <box label="person" occluded="0" xtl="100.00" ytl="20.00" xbr="150.00" ybr="200.00" z_order="0"></box>
  </image>
  <image id="1" name="b.jpg" width="640" height="480">
    <box occluded="1" xtl="12.00" ytl="22.00" xbr="52.00" ybr="122.00" z_order="0"></box>
  </image>
</annotations>
"#;

#[test]
fn an_empty_label_name_is_refused_with_a_suggestion_that_works() {
    let dir = tempfile::tempdir().unwrap();
    let file = write(dir.path(), "datumaro.xml", EMPTY_LABELS);
    let err = formats::import(&file, Target::Body).unwrap_err();
    let refusal = err.unmapped.as_ref().expect("a label refusal");
    assert!(refusal.0.iter().any(|u| u.label.is_empty()), "{err}");
    assert!(err.message.contains("(no label)  2 box"), "shown by name: {err}");
    assert!(err.message.contains("--label =skip"), "{err}");
    // The suggested arguments work from the command line, exactly as printed.
    let out = dir.path().join("p.footing.json");
    let (code, _, stderr) = footing(&["import", file.to_str().unwrap(), "-o", out.to_str().unwrap(), "--label", "=skip", "--label", "person=body"]);
    assert_eq!(code, 0, "{stderr}");
    let ds = footing::project::load(&out).unwrap();
    assert_eq!(boxes_of(&ds).len(), 1, "only the person box");
    // Mapped to body, the unlabelled boxes import like any others.
    let imported = formats::import_with(&file, &mapped(&[("", LabelChoice::Body), ("person", LabelChoice::Face)])).unwrap();
    let all = boxes_of(&imported.dataset);
    assert_eq!(all.iter().filter(|b| b.2 == Target::Body).count(), 2);
    assert_eq!(all.iter().filter(|b| b.2 == Target::Face).count(), 1);
}

/// A project export as Datumaro writes one: image ids repeat across subsets, and each task's
/// `<size>` is smaller than the images listed under it.
const PROJECT_SUBSETS: &str = r#"<?xml version="1.0" encoding="utf-8"?>
<annotations>
  <version>1.1</version>
  <meta>
    <project>
      <id>1</id><name>walkers</name>
      <tasks>
        <task><id>11</id><name>walk</name><size>1</size><mode>annotation</mode><subset>train</subset></task>
        <task><id>12</id><name>walk</name><size>1</size><mode>annotation</mode><subset>val</subset></task>
      </tasks>
      <labels><label><name>body</name></label></labels>
    </project>
  </meta>
  <image id="0" name="f0.jpg" subset="train" width="320" height="240">
    <box label="body" occluded="0" xtl="1" ytl="2" xbr="11" ybr="32"></box>
  </image>
  <image id="1" name="f1.jpg" subset="train" width="320" height="240">
    <box label="body" occluded="0" xtl="3" ytl="2" xbr="13" ybr="32"></box>
  </image>
  <image id="2" name="f2.jpg" subset="train" width="320" height="240"></image>
  <image id="0" name="g0.jpg" subset="val" width="640" height="480">
    <box label="body" occluded="0" xtl="5" ytl="6" xbr="25" ybr="66"></box>
  </image>
  <image id="1" name="g1.jpg" subset="val" width="640" height="480">
    <box label="body" occluded="0" xtl="7" ytl="6" xbr="27" ybr="66"></box>
  </image>
</annotations>
"#;

#[test]
fn a_project_export_with_ids_repeated_across_subsets_and_small_sizes_imports_per_subset() {
    let dir = tempfile::tempdir().unwrap();
    let file = write(dir.path(), "project.xml", PROJECT_SUBSETS);
    let imported = formats::import(&file, Target::Body).unwrap();
    let ds = &imported.dataset;
    assert_eq!(ds.name, "walkers");
    let seqs: Vec<(&str, u32, u32, u32)> = ds.sequences.iter().map(|s| (s.name.as_str(), s.frame_count, s.width, s.height)).collect();
    // Both tasks are named `walk`: the second is told apart by its id.
    assert_eq!(seqs, [("walk", 3, 320, 240), ("walk (task 12)", 2, 640, 480)]);
    let b = boxes_of(ds);
    assert_eq!(b.len(), 4);
    assert!(b.contains(&("walk (task 12)".into(), 1, Target::Body, 700, 600, 2000, 6000)), "{b:?}");
    // The same file with the subsets in one task's images (no task ids to separate them).
    let one_task = PROJECT_SUBSETS.replace("<task><id>12</id><name>walk</name><size>1</size><mode>annotation</mode><subset>val</subset></task>", "");
    let file = write(dir.path(), "one_task.xml", &one_task);
    let ds = formats::import(&file, Target::Body).unwrap().dataset;
    let names: Vec<(&str, u32)> = ds.sequences.iter().map(|s| (s.name.as_str(), s.frame_count)).collect();
    assert_eq!(names, [("walk (train)", 3), ("walk (val)", 2)]);
}

#[test]
fn an_id_listed_twice_in_one_subset_is_one_image_and_ids_keep_their_listed_order() {
    let dir = tempfile::tempdir().unwrap();
    let xml = r#"<annotations><version>1.1</version><meta><task><name>t</name><size>9</size></task></meta>
<image id="7" name="a.jpg"><box label="body" xtl="1" ytl="1" xbr="5" ybr="9"/></image>
<image id="3" name="b.jpg"><box label="body" xtl="2" ytl="1" xbr="6" ybr="9"/></image>
<image id="7" name="a.jpg"><box label="face" xtl="1" ytl="1" xbr="3" ybr="3"/></image>
</annotations>"#;
    let ds = formats::import(&write(dir.path(), "t.xml", xml), Target::Body).unwrap().dataset;
    assert_eq!(ds.sequences[0].frame_count, 2, "two images, whatever <size> says");
    let frames: Vec<(u32, Target)> = boxes_of(&ds).iter().map(|b| (b.1, b.2)).collect();
    assert_eq!(frames, [(0, Target::Body), (0, Target::Face), (1, Target::Body)]);
}

#[test]
fn empty_files_and_projects_are_refused_with_what_they_are() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out.footing.json");
    let o = out.to_str().unwrap();
    for (name, text, want) in [
        ("empty.xml", "", "not CVAT XML: the file is empty"),
        ("blank.xml", "\n \n", "not CVAT XML: the file is empty"),
        ("empty.txt", "", "the file is empty (pass --allow-empty"),
        ("blank.txt", "\n\n", "the file is empty (pass --allow-empty"),
        ("comments.txt", "# frame,id,x,y,w,h\n", "the file holds no rows (only comments)"),
    ] {
        let f = write(dir.path(), name, text);
        let (code, _, stderr) = footing(&["import", f.to_str().unwrap(), "-o", o]);
        assert_eq!(code, 2, "{name}: {stderr}");
        assert!(stderr.contains(name) && stderr.contains(want), "{name}: {stderr}");
        assert!(!out.exists(), "{name}: no project written");
    }
    // An empty MOT file is an empty success when asked for; an empty .xml never is CVAT.
    let f = write(dir.path(), "empty.txt", "");
    let (code, stdout, stderr) = footing(&["import", f.to_str().unwrap(), "-o", o, "--allow-empty"]);
    assert_eq!(code, 0, "{stderr}");
    assert!(stdout.contains("0 boxes"), "{stdout}");
    std::fs::remove_file(&out).unwrap();
    let f = write(dir.path(), "empty.xml", "");
    assert_eq!(footing(&["import", f.to_str().unwrap(), "-o", o, "--allow-empty"]).0, 2);
    // A project handed to import: what it is and what to do with it.
    let project = dir.path().join("mine.footing.json");
    footing::project::save(&footing::generate::dataset(&footing::generate::Spec { frames: 5, persons: 1, ..Default::default() }), &project).unwrap();
    let (code, _, stderr) = footing(&["import", project.to_str().unwrap(), "-o", o]);
    assert_eq!(code, 2);
    assert!(stderr.contains("this is a Footing project") && stderr.contains("footing open") && stderr.contains("footing export"), "{stderr}");
}

// ---- The property test: generated files against an independent reader of the same rules ----

#[derive(Clone, Debug)]
struct GenBox {
    label: usize,
    x: u16,
    y: u16,
    w: u16,
    h: u16,
}

#[derive(Clone, Debug)]
struct GenImage {
    id: u32,
    subset: usize,
    task: usize,
    boxes: Vec<GenBox>,
    tags: usize,
}

const LABELS: [&str; 4] = ["person", "", "head", "car"];
const SUBSETS: [&str; 3] = ["train", "val", "test"];

fn gen_file() -> impl Strategy<Value = (bool, usize, Vec<GenImage>)> {
    let gbox = (0..LABELS.len(), 0u16..600, 0u16..400, 1u16..80, 1u16..80).prop_map(|(label, x, y, w, h)| GenBox { label, x, y, w, h });
    let image = (0u32..6, 0..SUBSETS.len(), 0usize..2, prop::collection::vec(gbox, 0..3), 0usize..2).prop_map(|(id, subset, task, boxes, tags)| GenImage {
        id,
        subset,
        task,
        boxes,
        tags,
    });
    (any::<bool>(), 1usize..3, prop::collection::vec(image, 1..14))
}

fn gen_xml(project: bool, tasks: usize, images: &[GenImage], task_ids: bool) -> String {
    let mut x = String::from("<?xml version=\"1.0\" encoding=\"utf-8\"?>\n<annotations><version>1.1</version><meta>");
    let task = |i: usize| format!("<task><id>{}</id><name>task{i}</name><size>1</size><subset>{}</subset></task>", 100 + i, SUBSETS[i]);
    if project {
        x.push_str("<project><name>gen</name><tasks>");
        (0..tasks).for_each(|i| x.push_str(&task(i)));
        x.push_str("</tasks></project>");
    } else {
        x.push_str(&task(0));
    }
    x.push_str("</meta>\n");
    for im in images {
        let task_attr = if project && task_ids { format!(" task_id=\"{}\"", 100 + im.task.min(tasks - 1)) } else { String::new() };
        x.push_str(&format!("<image id=\"{}\" name=\"i{}.jpg\" subset=\"{}\"{task_attr} width=\"640\" height=\"480\">", im.id, im.id, SUBSETS[im.subset]));
        for b in &im.boxes {
            x.push_str(&format!(
                "<box label=\"{}\" occluded=\"0\" xtl=\"{}\" ytl=\"{}\" xbr=\"{}\" ybr=\"{}\" z_order=\"0\"></box>",
                LABELS[b.label],
                b.x,
                b.y,
                b.x + b.w,
                b.y + b.h
            ));
        }
        (0..im.tags).for_each(|_| x.push_str("<tag label=\"daytime\" source=\"manual\"></tag>"));
        x.push_str("</image>\n");
    }
    x.push_str("</annotations>\n");
    x
}

/// A box as the independent reader sees it: (frame, target, x, y, w, h) in hundredths.
type FrameBox = (u32, Target, i64, i64, i64, i64);

/// One (task, subset) group: its key, its frame count and its boxes.
type Group = ((usize, String), u32, Vec<FrameBox>);

/// The rules, read independently from the XML text: each image's group is (task, subset) with
/// the task from `task_id`, else the project's one task of that subset, else the first; a
/// group's frames are its distinct ids in listed order; boxes keep their mapped labels.
/// Returns per group (task, subset) its frame count and its boxes (frame, target, x, y, w, h).
fn independent(xml: &str, map: &BTreeMap<&str, Option<Target>>) -> Vec<Group> {
    let attr = |tag: &str, key: &str| -> Option<String> {
        let at = tag.find(&format!(" {key}=\""))? + key.len() + 3;
        Some(tag[at..].split('"').next()?.to_string())
    };
    let task_subsets: Vec<(String, String)> = xml
        .split("<task>")
        .skip(1)
        .map(|t| (t.split("<id>").nth(1).unwrap().split('<').next().unwrap().into(), t.split("<subset>").nth(1).unwrap().split('<').next().unwrap().into()))
        .collect();
    // Per group: its key, its image ids in listed order, its boxes.
    type Listing = ((usize, String), Vec<u32>, Vec<FrameBox>);
    let mut groups: Vec<Listing> = Vec::new();
    for chunk in xml.split("<image ").skip(1) {
        let (head, body) = chunk.split_once('>').unwrap();
        let head = format!(" {head}");
        let id: u32 = attr(&head, "id").unwrap().parse().unwrap();
        let subset = attr(&head, "subset").unwrap();
        let task = match attr(&head, "task_id") {
            Some(t) => task_subsets.iter().position(|(id, _)| *id == t).unwrap(),
            None => {
                let of: Vec<usize> = task_subsets.iter().enumerate().filter(|(_, (_, s))| *s == subset).map(|(i, _)| i).collect();
                if task_subsets.len() > 1 && of.len() == 1 { of[0] } else { 0 }
            }
        };
        let key = (task, subset);
        let g = match groups.iter().position(|g| g.0 == key) {
            Some(g) => g,
            None => {
                groups.push((key, Vec::new(), Vec::new()));
                groups.len() - 1
            }
        };
        let frame = match groups[g].1.iter().position(|i| *i == id) {
            Some(f) => f as u32,
            None => {
                groups[g].1.push(id);
                groups[g].1.len() as u32 - 1
            }
        };
        let body = body.split("</image>").next().unwrap();
        for b in body.split("<box ").skip(1) {
            let b = format!(" {}", b.split('>').next().unwrap());
            let label = attr(&b, "label").unwrap();
            let Some(target) = map[label.as_str()] else { continue };
            let v = |k: &str| (attr(&b, k).unwrap().parse::<f64>().unwrap() * 100.0).round() as i64;
            groups[g].2.push((frame, target, v("xtl"), v("ytl"), v("xbr") - v("xtl"), v("ybr") - v("ytl")));
        }
    }
    groups.sort_by_key(|g| g.0.0);
    groups
        .into_iter()
        .map(|(k, ids, mut boxes)| {
            (k, ids.len() as u32, {
                boxes.sort();
                boxes
            })
        })
        .collect()
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 200, .. ProptestConfig::default() })]

    #[test]
    fn generated_cvat_images_files_import_as_the_independent_reader_reads_them(
        (project, tasks, images) in gen_file(),
        task_ids in any::<bool>(),
        person_is_face in any::<bool>(),
    ) {
        let tasks = if project { tasks + 1 } else { 1 };
        let xml = gen_xml(project, tasks, &images, task_ids);
        let dir = tempfile::tempdir().unwrap();
        let file = write(dir.path(), "gen.xml", &xml);
        let person = if person_is_face { LabelChoice::Face } else { LabelChoice::Body };
        let choices = [("person", person), ("", LabelChoice::Body), ("head", LabelChoice::Face), ("car", LabelChoice::Skip)];
        let map: BTreeMap<&str, Option<Target>> = choices.iter().map(|(l, c)| (*l, c.target())).collect();
        let want = independent(&xml, &map);
        let opts = ImportOptions { allow_empty: true, ..mapped(&choices) };
        let got = formats::import_with(&file, &opts).map_err(|e| TestCaseError::fail(format!("{e}\n{xml}")))?.dataset;
        prop_assert_eq!(got.sequences.len(), want.len(), "{}", xml);
        for (seq, (_, frames, boxes)) in got.sequences.iter().zip(&want) {
            prop_assert_eq!(seq.frame_count, *frames, "{}: {}", seq.name, xml);
            let mine: Vec<FrameBox> = boxes_of(&Dataset { name: String::new(), sequences: vec![seq.clone()] })
                .into_iter().map(|(_, f, t, x, y, w, h)| (f, t, x, y, w, h)).collect();
            prop_assert_eq!(&mine, boxes, "{}: {}", seq.name, xml);
        }
    }
}
