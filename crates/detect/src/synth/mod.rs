//! The sample-scene generator: real photos of a person composited over a synthetic room,
//! moving along scripted paths that produce each failure event of the study's taxonomy, with
//! exact amodal body and face ground truth. Deterministic for a seed.
//!
//! The person photo is the public-domain NASA astronaut portrait shipped by scikit-image
//! (`assets/people/astronaut.png`); each actor is that photo with its own scale, tint and facing.

mod scene;
mod sprite;

pub use scene::{Actor, Script, Waypoint, sample_script};
pub use sprite::Sprite;

use std::path::Path;

use crate::generate::Rng;
use crate::model::{BBox, Dataset, Keyframe, MediaRef, Person, Sequence, Source, Tag, TagCategory, TagTarget, Target, Track};

pub const WIDTH: u32 = 640;
pub const HEIGHT: u32 = 480;
/// A person counts as occluded when less than this share of their body is visible.
pub const OCCLUDED_BELOW: f64 = 0.7;

/// Where one actor is in one frame.
#[derive(Clone, Copy, Debug)]
pub struct Placement {
    pub actor: usize,
    /// Image position of the sprite's top-left corner and its scale.
    pub left: f64,
    pub top: f64,
    pub scale: f64,
    /// Larger is nearer the camera (drawn later).
    pub depth: f64,
    pub flip: bool,
}

/// The background: a room with a wall, a floor and some furniture, with a little noise.
pub fn background(seed: u64) -> image::RgbImage {
    let mut rng = Rng::new(seed ^ 0xB4C6);
    let mut img = image::RgbImage::new(WIDTH, HEIGHT);
    let horizon = 300;
    for (x, y, p) in img.enumerate_pixels_mut() {
        let (fx, fy) = (f64::from(x) / f64::from(WIDTH), f64::from(y) / f64::from(HEIGHT));
        let c = if y < horizon {
            [200.0 - 40.0 * fy, 196.0 - 30.0 * fy, 185.0 - 20.0 * fx]
        } else {
            let stripe = if (x / 40 + y / 40) % 2 == 0 { 8.0 } else { -8.0 };
            [120.0 + stripe, 100.0 + stripe, 80.0 + 10.0 * fx]
        };
        *p = image::Rgb(c.map(|v| v.clamp(0.0, 255.0) as u8));
    }
    // Furniture: a few boxes (a door, a shelf, a table).
    let mut rect = |x0: u32, y0: u32, x1: u32, y1: u32, c: [u8; 3]| {
        for y in y0..y1.min(HEIGHT) {
            for x in x0..x1.min(WIDTH) {
                img.put_pixel(x, y, image::Rgb(c));
            }
        }
    };
    rect(40, 90, 130, 300, [150, 120, 90]);
    rect(470, 60, 600, 80, [90, 70, 60]);
    rect(470, 130, 600, 150, [90, 70, 60]);
    rect(250, 250, 420, 270, [110, 80, 60]);
    // A little texture on the wall (kept low: noise costs JPEG bytes).
    for _ in 0..400 {
        let (x, y) = (rng.below(0, WIDTH), rng.below(0, 300));
        let d = rng.range(-12.0, 12.0);
        for (dx, dy) in [(0, 0), (1, 0), (0, 1), (1, 1)] {
            if let Some(p) = img.get_pixel_mut_checked(x + dx, y + dy) {
                p.0 = p.0.map(|v| (f64::from(v) + d).clamp(0.0, 255.0) as u8);
            }
        }
    }
    img
}

/// Render one frame: the background with every placed actor, far ones first.
pub fn render(bg: &image::RgbImage, sprite: &Sprite, actors: &[Actor], placements: &[Placement]) -> image::RgbImage {
    let mut img = bg.clone();
    let mut order: Vec<&Placement> = placements.iter().collect();
    order.sort_by(|a, b| a.depth.total_cmp(&b.depth));
    for p in order {
        sprite.draw(&mut img, p, actors[p.actor].tint);
    }
    img
}

/// Amodal body and face boxes of a placement, and the share of the body left visible by the
/// actors in front of it.
pub fn boxes(sprite: &Sprite, p: &Placement, nearer: &[&Placement]) -> (BBox, BBox, f64) {
    let body = sprite.body_box(p);
    let face = sprite.face_box(p);
    let visible = sprite.visible_share(p, nearer, WIDTH, HEIGHT);
    (body, face, visible)
}

/// The ground truth of a script as a sequence (every frame a keyframe, exits as `outside`).
pub fn ground_truth(script: &Script, sprite: &Sprite) -> Sequence {
    let mut seq = Sequence::new(script.name.clone(), WIDTH, HEIGHT, script.frames, script.fps);
    seq.meta = script.meta.clone();
    let image = seq.image_rect();
    for (i, actor) in script.actors.iter().enumerate() {
        let mut body = Vec::new();
        let mut face = Vec::new();
        for f in 0..script.frames {
            let all = script.placements(f);
            let here = all.iter().find(|p| p.actor == i).map(|p| {
                let nearer: Vec<&Placement> = all.iter().filter(|q| q.actor != i && q.depth > p.depth).collect();
                let (b, fb, visible) = boxes(sprite, p, &nearer);
                (b, fb, visible < OCCLUDED_BELOW, sprite.face_hidden(p, &nearer))
            });
            // A target is present while any of its amodal box is inside the image.
            let body_box = here.filter(|h| h.0.fraction_inside(&image) > 0.0);
            let face_box = here.filter(|h| h.1.fraction_inside(&image) > 0.0);
            push_state(&mut body, f, body_box.map(|h| (h.0, h.2)));
            push_state(&mut face, f, face_box.map(|h| (h.1, h.2 || h.3)));
        }
        let mut person = Person { id: i as u32 + 1, role: actor.role, name: Some(actor.name.clone()), ..Person::default() };
        for (t, kfs) in [(Target::Body, body), (Target::Face, face)] {
            let mut kfs = kfs;
            while kfs.last().is_some_and(|k| k.outside) {
                kfs.pop();
            }
            if !kfs.is_empty() {
                *person.track_slot(t) = Some(Track { keyframes: kfs });
            }
        }
        seq.persons.push(person);
    }
    let mut events = script.events.clone();
    for p in &seq.persons {
        let Some(body) = p.track(Target::Body) else { continue };
        let mut run: Option<(u32, u32)> = None;
        let mut flush = |run: &mut Option<(u32, u32)>| {
            if let Some((a, b)) = run.take().filter(|(a, b)| b - a + 1 > PROLONGED) {
                events.push(Tag {
                    id: 0,
                    category: TagCategory::ProlongedOcclusion,
                    first_frame: a,
                    last_frame: b,
                    persons: vec![p.id],
                    target: TagTarget::Body,
                    note: format!("{} frames behind someone nearer", b - a + 1),
                });
            }
        };
        for b in body.boxes() {
            match (&mut run, b.occluded) {
                (Some(r), true) if r.1 + 1 == b.frame => r.1 = b.frame,
                (_, true) => {
                    flush(&mut run);
                    run = Some((b.frame, b.frame));
                }
                (_, false) => flush(&mut run),
            }
        }
        flush(&mut run);
    }
    events.sort_by_key(|e| (e.first_frame, e.persons.first().copied()));
    seq.tags = events.into_iter().enumerate().map(|(i, e)| Tag { id: i as u32 + 1, ..e }).collect();
    seq
}

/// Occlusions longer than this are "prolonged" in the study's taxonomy.
pub use crate::suggest::PROLONGED;

/// Append frame `f`'s keyframe: the box when present, an `outside` keyframe when it just left.
fn push_state(track: &mut Vec<Keyframe>, f: u32, state: Option<(BBox, bool)>) {
    match state {
        Some((bbox, occluded)) => track.push(Keyframe { frame: f, bbox, occluded, outside: false, source: Source::Manual }),
        None => {
            if let Some(last) = track.last().filter(|k| !k.outside).map(|k| k.bbox) {
                track.push(Keyframe::outside(f, last));
            }
        }
    }
}

/// ffmpeg reading raw RGB frames on stdin and writing H.264. One thread and bit-exact flags
/// make the file depend only on the frames and the ffmpeg build — the scaler's too: its SIMD
/// kernels for RGB → YUV round differently from CPU to CPU (an AMD EPYC with AVX2 gave other
/// bytes than the machine that first made the sample), its bit-exact path does not.
///
/// x264 too: its AVX-512 kernels (mbtree's float propagation among them) round differently
/// from its AVX2 ones, so on an AVX-512 CPU one GOP of the sample came out other bytes. Where
/// the CPU has AVX2, x264 is held to the AVX2 set, the same on both kinds of machine.
fn start_encoder(path: &Path, fps: f64) -> Result<std::process::Child, crate::media::encode::EncodeError> {
    let mut encode = "-c:v libx264 -preset slow -crf 23 -g 50 -bf 2 -threads 1 -vf scale=out_range=tv:flags=bitexact+accurate_rnd,format=yuv420p -map_metadata -1 -fflags +bitexact -flags:v +bitexact".to_string();
    if let Some(asm) = x264_cpu_set() {
        encode.push_str(&format!(" -x264-params asm={asm}"));
    }
    crate::media::encode::rgb_encoder(path, WIDTH, HEIGHT, fps, &encode)
}

/// x264's instruction sets up to AVX2, when this CPU has them all (naming one it lacks would
/// crash the encoder); `None` elsewhere, where x264 picks for itself.
fn x264_cpu_set() -> Option<&'static str> {
    #[cfg(target_arch = "x86_64")]
    {
        let avx2 = std::arch::is_x86_feature_detected!("avx2")
            && std::arch::is_x86_feature_detected!("fma")
            && std::arch::is_x86_feature_detected!("bmi2")
            && std::arch::is_x86_feature_detected!("lzcnt")
            && std::arch::is_x86_feature_detected!("sse4.2");
        if avx2 {
            return Some("MMX2,SSE,SSE2,SSE2Fast,LZCNT,SSE3,SSSE3,SSE4.2,AVX,FMA3,BMI2,AVX2");
        }
    }
    None
}

/// What `write` produced.
#[derive(Debug)]
pub struct Written {
    pub frames: u32,
    pub boxes: u64,
    pub project: std::path::PathBuf,
}

/// How `write` stores the frames.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Output {
    /// JPEG frames in `img1/` (the MOT image layout).
    pub frames: bool,
    /// An H.264 `<name>.mp4`, encoded by ffmpeg so that the same ffmpeg gives the same bytes.
    pub video: bool,
}

/// Why the scene was not written.
#[derive(Debug, thiserror::Error)]
pub enum SynthError {
    #[error("nothing to write: ask for frames, a video or both")]
    Nothing,
    #[error(transparent)]
    Image(#[from] image::ImageError),
    #[error(transparent)]
    Io(#[from] std::io::Error),
    #[error(transparent)]
    Encoder(#[from] crate::media::encode::EncodeError),
    #[error("ffmpeg could not encode {}: {stderr}", path.display())]
    Encode { path: std::path::PathBuf, stderr: String },
    #[error(transparent)]
    Project(#[from] crate::project::ProjectError),
}

/// Render the scene into `dir`: frames (`img1/000001.jpg…` and/or `<name>.mp4`), `seqinfo.ini`,
/// `<name>.footing.json`, and the MOT (`mot/`) and CVAT (`cvat/`) exports of its ground truth.
pub fn write(script: &Script, dir: &Path, output: Output, mut progress: impl FnMut(u32, u32)) -> Result<Written, SynthError> {
    if !(output.frames || output.video) {
        return Err(SynthError::Nothing);
    }
    let sprite = Sprite::load_default()?;
    let bg = background(script.seed);
    let img_dir = dir.join("img1");
    std::fs::create_dir_all(dir)?;
    let video_path = dir.join(format!("{}.mp4", script.name));
    let mut encoder = if output.video { Some(start_encoder(&video_path, script.fps)?) } else { None };
    for f in 0..script.frames {
        progress(f, script.frames);
        let frame = render(&bg, &sprite, &script.actors, &script.placements(f));
        if output.frames {
            let mut bytes = Vec::new();
            image::codecs::jpeg::JpegEncoder::new_with_quality(&mut bytes, 75).encode_image(&frame)?;
            crate::project::write_atomic(&img_dir.join(format!("{:06}.jpg", f + 1)), &bytes)?;
        }
        if let Some(child) = &mut encoder {
            use std::io::Write as _;
            child.stdin.as_mut().expect("piped").write_all(frame.as_raw())?;
        }
    }
    if let Some(mut child) = encoder {
        drop(child.stdin.take());
        let out = child.wait_with_output()?;
        if !out.status.success() {
            return Err(SynthError::Encode { path: video_path, stderr: String::from_utf8_lossy(&out.stderr).into_owned() });
        }
    }
    let mut seq = ground_truth(script, &sprite);
    seq.media = if output.video { MediaRef::Video { path: format!("{}.mp4", script.name) } } else { MediaRef::ImageFolder { path: "img1".into() } };
    if output.frames {
        let mut info = crate::formats::seqinfo::SeqInfo::of(&seq);
        info.im_dir = "img1".into();
        crate::project::write_atomic(&dir.join("seqinfo.ini"), info.to_ini().as_bytes())?;
    }
    let boxes = seq.box_count();
    let ds = Dataset { name: script.name.clone(), sequences: vec![seq] };
    let project = dir.join(format!("{}{}", script.name, crate::project::EXTENSION));
    crate::project::save(&ds, &project)?;
    let _ = std::fs::remove_file(crate::project::backup_path(&project));
    crate::formats::export(&ds, crate::formats::ExportFormat::Mot, &dir.join("mot"), "sample")?;
    crate::formats::export(&ds, crate::formats::ExportFormat::CvatVideo, &dir.join("cvat").join(format!("{}.xml", script.name)), "sample")?;
    Ok(Written { frames: script.frames, boxes, project })
}
