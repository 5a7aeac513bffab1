//! `footing export --format video --anonymize`: per sequence an anonymised video (H.264 through
//! the same ffmpeg, same frame count, size and rate) or frame folder, the project and its MOT /
//! CVAT ground truth pointing at the new media, and `anonymize-report.json`.
//!
//! Everything is written into a staging folder beside the output and moved into place only when
//! every sequence succeeded: bad input or a failed encode leaves nothing behind.

use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::Child;
use std::sync::atomic::{AtomicBool, Ordering};

use super::error::{AnonymizeError, Step as _, refused};
use serde::Serialize;

use super::{Params, paint, plan};
use crate::formats::{self, ExportFormat};
use crate::media::{self, FrameSource};
use crate::model::{Dataset, MediaRef, PersonId, Sequence};

/// What one sequence's export did.
#[derive(Clone, Debug, Serialize)]
pub struct SequenceReport {
    pub name: String,
    /// The written media, relative to the output folder.
    pub media: String,
    pub frames: u32,
    pub width: u32,
    pub height: u32,
    pub fps: f64,
    /// Persons whose face stays visible (consent or `--keep`).
    pub kept: Vec<PersonId>,
    /// Persons covered; of those, the ones covered from their body's head region.
    pub covered: Vec<PersonId>,
    pub covered_from_body: Vec<PersonId>,
    /// Rectangles painted, over all frames.
    pub regions: u64,
    /// Frames with at least one rectangle.
    pub frames_covered: u32,
    /// Of `regions`, those the detector pass added (faces the tracks do not hold).
    pub detector_regions: u64,
    /// Filled in by the leak check.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub leak_check: Option<super::leaks::LeakReport>,
}

#[derive(Clone, Debug, Serialize)]
pub struct Report {
    pub format: &'static str,
    pub method: super::Method,
    pub margin: f64,
    pub dilate_frames: u32,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub detector_pass: Option<String>,
    pub sequences: Vec<SequenceReport>,
    /// Leaks over all sequences (0 when the check did not run).
    pub leaks: usize,
    pub seconds: f64,
}

/// Check everything that can be checked before a byte is written.
fn validate(ds: &Dataset, base: &Path, p: &Params) -> Result<Vec<PathBuf>, AnonymizeError> {
    if ds.sequences.is_empty() {
        return Err(refused!("the project has no sequences"));
    }
    for id in &p.keep {
        if !ds.sequences.iter().any(|s| s.person(*id).is_some()) {
            return Err(refused!("--keep {id}: no person P{id} in any sequence"));
        }
    }
    let mut media = Vec::new();
    for seq in &ds.sequences {
        if !seq.persons.iter().any(|x| x.face.as_ref().is_some_and(|t| !t.is_empty())) {
            return Err(refused!(
                "sequence '{}' has no face tracks: anonymisation follows the verified face tracks (pre-fill faces, or draw them); \
                 persons without one are covered by their body's head region, but a sequence with none at all is refused",
                seq.name
            ));
        }
        let Some(path) = seq.media.resolve(base) else { return Err(refused!("sequence '{}' has no media to anonymise", seq.name)) };
        if !path.exists() {
            return Err(refused!("sequence '{}': media {} not found", seq.name, path.display()));
        }
        media.push(path);
    }
    Ok(media)
}

fn start_encoder(path: &Path, width: u32, height: u32, fps: f64) -> Result<Child, AnonymizeError> {
    // Near-lossless outside the covered regions (they are what a dataset is published for);
    // one frame in, one frame out, at the source's rate.
    let encode = "-c:v libx264 -preset veryfast -crf 17 -pix_fmt yuv420p -fps_mode passthrough -map_metadata -1";
    Ok(media::encode::rgb_encoder(path, width, height, fps, encode)?)
}

/// Where each frame goes.
enum Sink {
    Video(Child, PathBuf),
    Folder(PathBuf, Vec<String>),
}

impl Sink {
    fn put(&mut self, index: u32, img: &image::RgbImage) -> Result<(), AnonymizeError> {
        match self {
            Sink::Video(child, path) => {
                let stdin = child.stdin.as_mut().expect("piped");
                stdin.write_all(img.as_raw()).step(|| format!("writing frame {} to ffmpeg for {}", index + 1, path.display()))
            }
            Sink::Folder(dir, names) => {
                let path = dir.join(&names[index as usize]);
                let jpeg = path.extension().is_some_and(|e| e.eq_ignore_ascii_case("jpg") || e.eq_ignore_ascii_case("jpeg"));
                let written = if jpeg {
                    // Quality 95, not the encoder's default 75: a published dataset's frames.
                    std::fs::File::create(&path)
                        .map_err(image::ImageError::IoError)
                        .and_then(|f| image::codecs::jpeg::JpegEncoder::new_with_quality(std::io::BufWriter::new(f), 95).encode_image(img))
                } else {
                    img.save(&path)
                };
                written.step(|| format!("writing {}", path.display()))
            }
        }
    }

    fn finish(self) -> Result<(), AnonymizeError> {
        if let Sink::Video(mut child, path) = self {
            drop(child.stdin.take());
            let out = child.wait_with_output()?;
            if !out.status.success() {
                return Err(refused!("ffmpeg failed writing {}: {}", path.display(), String::from_utf8_lossy(&out.stderr).trim()));
            }
        }
        Ok(())
    }
}

/// Anonymise one sequence from `source` into `dir` (inside the staging folder).
#[allow(clippy::too_many_arguments)] // each is one thing the export threads through; a struct would only rename them
fn sequence(
    seq: &Sequence,
    source: &dyn FrameSource,
    stage: &Path,
    folder: &str,
    p: &Params,
    mut pass: Option<&mut (crate::detect::Model, f64)>,
    cancel: &AtomicBool,
    progress: &mut dyn FnMut(u32),
) -> Result<(SequenceReport, MediaRef), AnonymizeError> {
    let (width, height) = source.size();
    if (width, height) != (seq.width, seq.height) {
        return Err(refused!("sequence '{}': the media is {width}x{height}, the annotations {}x{}", seq.name, seq.width, seq.height));
    }
    let frames = source.len().min(seq.frame_count);
    let regions = plan(seq, p);
    let dir = stage.join(folder);
    std::fs::create_dir_all(&dir)?;
    let (mut sink, media, rel) = match &seq.media {
        MediaRef::ImageFolder { .. } => {
            let img1 = dir.join("img1");
            std::fs::create_dir_all(&img1)?;
            let names = (0..frames).map(|f| formats::image_name(seq, f)).collect();
            (Sink::Folder(img1, names), MediaRef::ImageFolder { path: format!("{folder}/img1") }, format!("{folder}/img1"))
        }
        _ => {
            let file = format!("{folder}.mp4");
            let path = dir.join(&file);
            (Sink::Video(start_encoder(&path, width, height, seq.fps)?, path), MediaRef::Video { path: format!("{folder}/{file}") }, format!("{folder}/{file}"))
        }
    };
    let (mut painted, mut frames_covered, mut detected) = (0u64, 0u32, 0u64);
    let kept = super::kept(seq, p);
    for f in 0..frames {
        if cancel.load(Ordering::Relaxed) {
            return Err(refused!("cancelled after {f} of {frames} frames"));
        }
        let mut img = source.frame(f).step(|| format!("sequence '{}', frame {}", seq.name, f + 1))?;
        // The detector sees the source frame, before any cover.
        let mut extra = Vec::new();
        if let Some((model, threshold)) = pass.as_deref_mut() {
            let kept_faces = super::kept_faces_at(seq, &kept, f);
            for d in model.detect(model.preprocessor().prepare(&img))? {
                if d.score >= *threshold && super::kept_face_under(&d.bbox, &kept_faces, width, height).is_none() {
                    let b = crate::model::BBox::new(d.bbox[0], d.bbox[1], d.bbox[2] - d.bbox[0], d.bbox[3] - d.bbox[1]);
                    extra.extend(super::cover(&b, p.margin, width, height));
                }
            }
        }
        let here = &regions[f as usize];
        for r in here.iter().map(|r| &r.bbox).chain(&extra) {
            paint::cover(&mut img, r, p.method);
        }
        painted += (here.len() + extra.len()) as u64;
        detected += extra.len() as u64;
        frames_covered += u32::from(!here.is_empty() || !extra.is_empty());
        sink.put(f, &img)?;
        progress(f + 1);
    }
    sink.finish()?;
    let kept: Vec<PersonId> = super::kept(seq, p).into_iter().collect();
    let mut covered: Vec<PersonId> = regions.iter().flatten().map(|r| r.person).collect();
    covered.sort_unstable();
    covered.dedup();
    let mut from_body: Vec<PersonId> = regions.iter().flatten().filter(|r| r.from_body).map(|r| r.person).collect();
    from_body.sort_unstable();
    from_body.dedup();
    let report = SequenceReport {
        name: seq.name.clone(),
        media: rel,
        frames,
        width,
        height,
        fps: seq.fps,
        kept,
        covered,
        covered_from_body: from_body,
        regions: painted,
        frames_covered,
        detector_regions: detected,
        leak_check: None,
    };
    Ok((report, media))
}

/// The whole export (relative media resolved against `base`, the project's folder).
/// `progress(done, total)` counts frames over all sequences.
pub fn export(
    ds: &Dataset,
    base: &Path,
    out: &Path,
    p: &Params,
    cancel: &AtomicBool,
    mut progress: impl FnMut(u64, u64),
) -> Result<(Report, Dataset), AnonymizeError> {
    let clock = std::time::Instant::now();
    let media_paths = validate(ds, base, p)?;
    // The detector pass's model loads before anything is written, as the leak check's do.
    let mut pass = p.detector_pass.as_deref().map(|arg| super::leaks::load_face_detector(arg, 0.5, "detector pass")).transpose()?;
    if out.exists() && std::fs::read_dir(out).map(|mut d| d.next().is_some()).unwrap_or(true) {
        return Err(refused!("{}: exists and is not empty (an anonymised export writes a fresh folder)", out.display()));
    }
    let parent = out.parent().filter(|p| !p.as_os_str().is_empty()).unwrap_or(Path::new("."));
    std::fs::create_dir_all(parent).step(|| format!("creating {}", parent.display()))?;
    let stage = tempfile::Builder::new().prefix(".footing-anonymize-").tempdir_in(parent).step(|| format!("a staging folder in {}", parent.display()))?;
    let sources: Vec<Box<dyn FrameSource>> = media_paths.iter().map(|m| media::open(m).map_err(AnonymizeError::from)).collect::<Result<_, _>>()?;
    let total: u64 = ds.sequences.iter().zip(&sources).map(|(s, src)| u64::from(src.len().min(s.frame_count))).sum();
    let folders = crate::names::unique_components(ds.sequences.iter().map(|s| s.name.as_str()));
    let mut published = ds.clone();
    let mut reports = Vec::new();
    let mut done = 0u64;
    for (i, seq) in ds.sequences.iter().enumerate() {
        let before = done;
        let (report, media) =
            sequence(seq, sources[i].as_ref(), stage.path(), &folders[i], p, pass.as_mut(), cancel, &mut |f| progress(before + u64::from(f), total))?;
        done += u64::from(report.frames);
        published.sequences[i].media = media;
        // Pre-fill's proposals hold the faces' boxes and appearance: not for publication.
        published.sequences[i].proposals.clear();
        reports.push(report);
    }
    crate::project::save(&published, &stage.path().join("anonymized.footing.json"))?;
    formats::export(&published, ExportFormat::Mot, &stage.path().join("mot"), "anonymized")?;
    formats::export(&published, ExportFormat::CvatVideo, &stage.path().join("cvat"), "anonymized")?;
    let report = Report {
        format: "footing-anonymize-report",
        method: p.method,
        margin: p.margin,
        dilate_frames: p.dilate,
        detector_pass: p.detector_pass.clone(),
        sequences: reports,
        leaks: 0,
        seconds: clock.elapsed().as_secs_f64(),
    };
    // Into place: the staging folder becomes the output.
    if out.exists() {
        std::fs::remove_dir(out).step(|| format!("replacing the empty folder {}", out.display()))?;
    }
    let staged = stage.keep();
    std::fs::rename(&staged, out).step(|| format!("moving {} to {}", staged.display(), out.display()))?;
    Ok((report, published))
}

/// Write the report beside the export.
pub fn write_report(out: &Path, report: &Report) -> Result<(), AnonymizeError> {
    let bytes = serde_json::to_vec_pretty(report)?;
    crate::project::write_atomic(&out.join("anonymize-report.json"), &bytes)?;
    Ok(())
}
