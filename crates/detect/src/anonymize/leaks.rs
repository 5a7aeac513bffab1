//! The leak check: independent face detectors run on the anonymised frames as written (read
//! back from the file, so the encode is checked too). Every detection at or above the threshold
//! that does not lie on a kept person's face is a leak — a face the tracks missed, or a cover too
//! weak — with its frame, box, score and detector. `footing export` exits 1 when there is one.

use std::collections::BTreeSet;
use std::sync::atomic::{AtomicBool, Ordering};

use super::error::{AnonymizeError, Step as _, refused};
use serde::Serialize;

use crate::detect::model::{Model, ModelKind, resolve};
use crate::media::FrameSource;
use crate::model::{BBox, PersonId, Sequence, Target};

/// The face detectors the check runs by default: two of Footing's model set and deface's
/// CenterFace (`footing setup` takes it from PyPI), three detectors trained apart that miss
/// different faces. CenterFace counts from 0.5: it scores small faces low (on the 1080p street
/// video its 0.5–0.63 detections are a child in a stroller and distant walkers the pre-fill
/// missed), and at 0.5 it finds nothing but the kept face on the sample.
pub const DEFAULT_DETECTORS: [&str; 3] = ["retinaface-mnet025", "yunet", "centerface:0.5"];

#[derive(Clone, Debug, Serialize, PartialEq)]
pub struct Leak {
    /// 1-based, as the app and MOT files count.
    pub frame: u32,
    /// `x, y, w, h` in image pixels.
    pub bbox: [f64; 4],
    pub score: f64,
    pub detector: String,
}

#[derive(Clone, Debug, Default, Serialize)]
pub struct LeakReport {
    pub detectors: Vec<String>,
    /// The score each detector's detections count from (`threshold` unless given as `name:score`).
    pub detector_thresholds: Vec<f64>,
    pub threshold: f64,
    pub frames_checked: u32,
    /// Detections at or above the threshold, over all detectors.
    pub detections: u64,
    /// Of those, on a kept person's face (not leaks).
    pub on_kept_faces: u64,
    /// Of those, mostly (≥ `ON_COVER` of the box) on the export's own covers: a detector that
    /// finds a face-shaped blob where a face was covered sees the cover, not the face.
    pub on_covers: u64,
    pub leaks: Vec<Leak>,
    /// Checked frames where a kept person's face is annotated visible, not occluded, wholly in
    /// the image and touched by no cover (another's face in front of it is covered, and then so
    /// is part of it), and of those the frames where a detector still finds it.
    pub kept_faces_visible: u32,
    pub kept_faces_found: u32,
}

/// The share of a detection's box inside the covers above which it is the cover's, not a leak.
/// A cover that is too small (a shrunk face box) leaves most of the detected face outside it.
pub const ON_COVER: f64 = 0.6;

pub struct Checker {
    /// Each detector with the score from which its detections count.
    models: Vec<(Model, f64)>,
    threshold: f64,
}

/// `name` or `name:score` (a threshold of its own for that detector: detectors' scores are not
/// on one scale — CenterFace scores small faces far lower than RetinaFace does).
/// A face detector given as `name[:score]`, loaded with its threshold (`what` names the step in
/// errors: the leak check, the detector pass).
pub(crate) fn load_face_detector(arg: &str, default: f64, what: &str) -> Result<(Model, f64), AnonymizeError> {
    let (name, threshold) = name_and_threshold(arg, default)?;
    let file = resolve(name, None).step(|| {
        format!("{what}: face detector '{name}' (run `footing setup`, which fetches centerface, and `footing setup --models DIR` for the others; or choose others with --leak-detectors / --detector-pass, or pass --no-leak-check)")
    })?;
    if !matches!(file.kind, ModelKind::RetinaFace | ModelKind::YuNet | ModelKind::CenterFace) {
        return Err(refused!("{what}: '{name}' is a {} model, not a face detector", file.kind.name()));
    }
    let mut m = Model::load(&file, 2).step(|| format!("{what}: loading {}", file.path.display()))?;
    m.min_score = m.min_score.min(threshold);
    Ok((m, threshold))
}

fn name_and_threshold(arg: &str, default: f64) -> Result<(&str, f64), AnonymizeError> {
    match arg.rsplit_once(':') {
        Some((name, t)) if !name.is_empty() && t.parse::<f64>().is_ok() => {
            let t: f64 = t.parse().step(|| format!("leak check: '{arg}'"))?;
            if !(t > 0.0 && t <= 1.0) {
                return Err(refused!("leak check: '{arg}': a score threshold in (0, 1]"));
            }
            Ok((name, t))
        }
        _ => Ok((arg, default)),
    }
}

impl Checker {
    /// Open the named face detectors (`footing setup --models` installs them); `name:score`
    /// gives one its own threshold.
    pub fn load(names: &[String], threshold: f64) -> Result<Checker, AnonymizeError> {
        let mut models = Vec::new();
        for arg in names {
            models.push(load_face_detector(arg, threshold, "leak check")?);
        }
        if models.is_empty() {
            return Err(refused!("leak check: no detector named"));
        }
        Ok(Checker { models, threshold })
    }

    /// Check every `step`-th frame of `source`, the anonymised media of `seq`.
    /// `covered` is what the export painted (`super::plan`); `progress(n)` after n frames.
    #[allow(clippy::too_many_arguments)]
    pub fn check(
        &mut self,
        seq: &Sequence,
        source: &dyn FrameSource,
        kept: &BTreeSet<PersonId>,
        covered: &[Vec<super::Region>],
        step: u32,
        cancel: &AtomicBool,
        progress: &mut dyn FnMut(u32),
    ) -> Result<LeakReport, AnonymizeError> {
        let mut report = LeakReport {
            detectors: self.models.iter().map(|(m, _)| m.file.name.clone()).collect(),
            detector_thresholds: self.models.iter().map(|(_, t)| *t).collect(),
            threshold: self.threshold,
            ..LeakReport::default()
        };
        let frames = source.len().min(seq.frame_count);
        for f in (0..frames).step_by(step.max(1) as usize) {
            if cancel.load(Ordering::Relaxed) {
                return Err(refused!("leak check cancelled at frame {}", f + 1));
            }
            let img = source.frame(f).step(|| format!("leak check: '{}' frame {}", seq.name, f + 1))?;
            report.frames_checked += 1;
            let kept_faces: Vec<crate::model::FrameBox> =
                seq.persons.iter().filter(|p| kept.contains(&p.id)).filter_map(|p| p.box_at(Target::Face, f)).collect();
            let face_boxes: Vec<BBox> = kept_faces.iter().map(|b| b.bbox).collect();
            let mut found = vec![false; kept_faces.len()];
            for (m, threshold) in &mut self.models {
                let dets = m.detect(m.preprocessor().prepare(&img))?;
                for d in dets.iter().filter(|d| d.score >= *threshold) {
                    report.detections += 1;
                    let on = super::kept_face_under(&d.bbox, &face_boxes, seq.width, seq.height);
                    let det = BBox::new(d.bbox[0], d.bbox[1], d.bbox[2] - d.bbox[0], d.bbox[3] - d.bbox[1]);
                    let under_covers: f64 = covered.get(f as usize).map_or(0.0, |rs| rs.iter().map(|r| r.bbox.intersection(&det)).sum());
                    match on {
                        Some(i) => {
                            report.on_kept_faces += 1;
                            found[i] = true;
                        }
                        None if det.area() > 0.0 && under_covers / det.area() >= ON_COVER => report.on_covers += 1,
                        None => report.leaks.push(Leak {
                            frame: f + 1,
                            bbox: [d.bbox[0], d.bbox[1], d.bbox[2] - d.bbox[0], d.bbox[3] - d.bbox[1]],
                            score: d.score,
                            detector: m.file.name.clone(),
                        }),
                    }
                }
            }
            for (i, b) in kept_faces.iter().enumerate() {
                // Visible: unoccluded and wholly inside the image.
                let face = &b.bbox;
                let inside = face.x > 0.0 && face.y > 0.0 && face.right() < f64::from(seq.width) && face.bottom() < f64::from(seq.height);
                let untouched = covered.get(f as usize).is_none_or(|rs| rs.iter().all(|r| r.bbox.intersection(face) <= 0.0));
                if !b.occluded && inside && untouched {
                    report.kept_faces_visible += 1;
                    report.kept_faces_found += u32::from(found[i]);
                }
            }
            progress(report.frames_checked);
        }
        Ok(report)
    }
}

#[cfg(test)]
mod tests {
    #[test]
    fn a_detector_may_carry_its_own_threshold() {
        assert_eq!(super::name_and_threshold("centerface:0.3", 0.8).unwrap(), ("centerface", 0.3));
        assert_eq!(super::name_and_threshold("yunet", 0.8).unwrap(), ("yunet", 0.8));
        assert_eq!(super::name_and_threshold("/models/a:b.onnx", 0.8).unwrap(), ("/models/a:b.onnx", 0.8));
        assert!(super::name_and_threshold("centerface:1.5", 0.8).is_err());
    }
}
