//! Image snapshots of the app, rendered by wgpu on this machine's software Vulkan (Mesa's
//! lavapipe; `.ci/run` installs mesa-vulkan-drivers). The reference images are in
//! tests/snapshots/; `UPDATE_SNAPSHOTS=1 cargo test --test gui_snapshot` rewrites them.
#![cfg(feature = "gui")]

use egui::vec2;
use egui_kittest::{Harness, SnapshotOptions};
use footing::gui::{App, Document};
use footing::model::{BBox, Dataset, Keyframe, Person, Sequence, Tag, TagCategory, TagTarget, Target, Track};

fn harness(app: App) -> Harness<'static, App> {
    Harness::builder().with_size(vec2(1280.0, 800.0)).with_max_steps(30).wgpu().build_ui_state(|ui, app: &mut App| app.ui(ui), app)
}

/// Software rasterisers differ in a few anti-aliased edge pixels between driver versions; a
/// changed layout, colour or missing element moves thousands.
fn options() -> SnapshotOptions {
    SnapshotOptions::new().threshold(1.0).max_failed_pixels(400)
}

#[test]
fn annotator_with_boxes_tags_and_selection() {
    let mut seq = Sequence::new("crossing", 640, 480, 120, 25.0);
    for (id, x0, x1) in [(1u32, 40.0, 480.0), (2, 480.0, 40.0)] {
        let mut p = Person::new(id);
        p.body = Some(Track::new(vec![
            Keyframe::new(0, BBox::new(x0, 100.0, 100.0, 250.0)),
            Keyframe::new(60, BBox::new((x0 + x1) / 2.0, 110.0, 100.0, 250.0)).occluded(id == 2),
            Keyframe::new(119, BBox::new(x1, 100.0, 100.0, 250.0)),
        ]));
        p.face = Some(Track::new(vec![Keyframe::new(0, BBox::new(x0 + 30.0, 110.0, 40.0, 45.0)), Keyframe::new(119, BBox::new(x1 + 30.0, 110.0, 40.0, 45.0))]));
        seq.persons.push(p);
    }
    seq.tags.push(Tag {
        id: 1,
        category: TagCategory::ProlongedOcclusion,
        first_frame: 50,
        last_frame: 85,
        persons: vec![2],
        target: TagTarget::Body,
        note: String::new(),
    });
    let doc = Document::new(Dataset { name: "t".into(), sequences: vec![seq] }, None, std::env::temp_dir());
    let mut app = App::new(doc);
    app.nav.frame = 30;
    app.nav.selection = Some((1, Target::Body));
    let mut h = harness(app);
    h.run();
    h.snapshot_options("annotator_boxes", &options());
}

#[test]
fn the_sample_video_frame_with_its_ground_truth() {
    footing::setup::ensure_ffmpeg(false).unwrap();
    let sample = std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("sample_data");
    let mut app = App::open_path(&sample).unwrap();
    app.nav.frame = 182;
    let mut h = harness(app);
    let deadline = std::time::Instant::now() + std::time::Duration::from_secs(60);
    while !h.state().texture_is_current() && std::time::Instant::now() < deadline {
        h.step();
        std::thread::sleep(std::time::Duration::from_millis(10));
    }
    assert!(h.state().texture_is_current(), "frame 183 decoded");
    // The status bar counts cached frames: wait until the prefetcher has filled its window
    // (the count stays put for half a second) so the picture does not depend on timing.
    let mut last = (h.state().frames.cached(), std::time::Instant::now());
    while last.1.elapsed() < std::time::Duration::from_millis(500) && std::time::Instant::now() < deadline {
        std::thread::sleep(std::time::Duration::from_millis(20));
        let now = h.state().frames.cached();
        if now != last.0 {
            last = (now, std::time::Instant::now());
        }
    }
    eprintln!("cached after settling: {:?} in {:?}", h.state().frames.cached(), last.1.elapsed());
    h.run();
    h.snapshot_options("sample_frame_183", &options());
}
