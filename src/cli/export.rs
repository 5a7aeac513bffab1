use std::path::PathBuf;
use std::process::ExitCode;

use crate::formats::{self, ExportFormat};

#[derive(clap::Args, Debug)]
pub struct Args {
    /// The project file.
    pub project: PathBuf,
    /// `video`: the anonymised media of every sequence with its ground truth (needs --anonymize).
    #[arg(long, value_parser = ["mot", "cvat-video", "cvat-images", "video"])]
    pub format: String,
    /// Output: a folder (MOT: TrackEval's GT folder; CVAT: one XML per sequence) or, for CVAT and a
    /// single sequence, an `.xml` file.
    #[arg(short, long)]
    pub output: PathBuf,
    /// Benchmark name in the MOT layout (`<bench>-body`, `<bench>-face`).
    #[arg(long, default_value = "footing")]
    pub bench: String,
    /// Cover every face but those of persons who agreed (consent) or are named by --keep.
    #[arg(long)]
    pub anonymize: bool,
    #[arg(long, default_value = "pixelate", value_parser = ["pixelate", "blur", "fill"])]
    pub method: String,
    /// Person ids whose faces stay visible, besides those with consent in the project.
    #[arg(long, value_delimiter = ',')]
    pub keep: Vec<u32>,
    /// Fraction of a face box's size added on each side.
    #[arg(long, default_value_t = 0.2)]
    pub margin: f64,
    /// Frames before and after each face box that it covers too.
    #[arg(long, default_value_t = 3)]
    pub dilate_frames: u32,
    /// Skip the leak check (independent face detectors on the written frames).
    #[arg(long)]
    pub no_leak_check: bool,
    /// Also cover every face this detector finds in each source frame (`name` or `name:score`,
    /// default score 0.5), besides the tracks': faces nobody annotated. Kept faces stay visible.
    #[arg(long, value_name = "MODEL[:SCORE]")]
    pub detector_pass: Option<String>,
    /// Face detectors of the leak check; `name:score` gives one its own threshold (e.g. centerface:0.4).
    #[arg(long, value_delimiter = ',', default_values_t = crate::anonymize::leaks::DEFAULT_DETECTORS.map(String::from))]
    pub leak_detectors: Vec<String>,
    /// A detection at or above this score off every kept face is a leak (0.8: a usual operating
    /// point of both detectors; lower finds more, and more false alarms on clothes and patterns).
    #[arg(long, default_value_t = 0.8)]
    pub leak_threshold: f64,
    /// Check every N-th frame only (1: every frame).
    #[arg(long, default_value_t = 1)]
    pub leak_every: u32,
}

pub fn run(a: Args, quiet: bool) -> super::CliResult {
    if a.format == "video" || a.anonymize {
        anyhow::ensure!(a.format == "video", "--anonymize writes media: use it with --format video (its ground truth is written beside it)");
        anyhow::ensure!(a.anonymize, "--format video writes anonymised media only: add --anonymize");
        return anonymized(a, quiet);
    }
    let format = match a.format.as_str() {
        "mot" => ExportFormat::Mot,
        "cvat-video" => ExportFormat::CvatVideo,
        _ => ExportFormat::CvatImages,
    };
    let ds = super::load_project(&a.project)?;
    let bar = super::spinner(quiet, format!("writing {}", a.output.display()));
    let summary = formats::export(&ds, format, &a.output, &a.bench)?;
    bar.finish_and_clear();
    println!("exported {} tracks, {} boxes → {}", summary.tracks, summary.boxes, a.output.display());
    Ok(ExitCode::SUCCESS)
}

fn anonymized(a: Args, quiet: bool) -> super::CliResult {
    use crate::anonymize::publish::{LeakOptions, Stage, publish};
    use crate::anonymize::{Method, Params};
    anyhow::ensure!((0.0..=2.0).contains(&a.margin), "--margin {}: a fraction of the face box, 0 to 2", a.margin);
    anyhow::ensure!(a.leak_threshold > 0.0 && a.leak_threshold <= 1.0, "--leak-threshold {}: a score in (0, 1]", a.leak_threshold);
    let ds = super::load_project(&a.project)?;
    let params = Params {
        method: Method::parse(&a.method).expect("clap checked"),
        margin: a.margin,
        dilate: a.dilate_frames,
        keep: a.keep.iter().copied().collect(),
        detector_pass: a.detector_pass.clone(),
    };
    let leak = (!a.no_leak_check).then(|| LeakOptions { detectors: a.leak_detectors.clone(), threshold: a.leak_threshold, every: a.leak_every });
    let cancel = std::sync::atomic::AtomicBool::new(false);
    let bar = super::spinner(quiet, "anonymising");
    let base = a.project.parent().unwrap_or(std::path::Path::new("."));
    let report = publish(&ds, base, &a.output, &params, leak.as_ref(), &cancel, |stage, done, total| {
        let what = if stage == Stage::Writing { "anonymising" } else { "leak check" };
        bar.set_message(format!("{what}: frame {done} of {total}"));
    })?;
    bar.finish_and_clear();
    let leaks_total = report.leaks;
    for s in &report.sequences {
        println!(
            "{}: {} frames → {} ({} regions on {} frames; covered P{:?}, kept P{:?})",
            s.name,
            s.frames,
            a.output.join(&s.media).display(),
            s.regions,
            s.frames_covered,
            s.covered,
            s.kept
        );
        if let Some(c) = &s.leak_check {
            println!(
                "  leak check ({}, score >= {}): {} frames, {} detections, {} on kept faces, {} on covers, {} leaks; kept faces found on {} of {} visible",
                c.detectors
                    .iter()
                    .zip(&c.detector_thresholds)
                    .map(|(d, t)| if *t == c.threshold { d.clone() } else { format!("{d} >= {t}") })
                    .collect::<Vec<_>>()
                    .join(" + "),
                c.threshold,
                c.frames_checked,
                c.detections,
                c.on_kept_faces,
                c.on_covers,
                c.leaks.len(),
                c.kept_faces_found,
                c.kept_faces_visible
            );
            for l in c.leaks.iter().take(20) {
                println!(
                    "  leak: frame {} box {:.0},{:.0},{:.0},{:.0} score {:.2} ({})",
                    l.frame, l.bbox[0], l.bbox[1], l.bbox[2], l.bbox[3], l.score, l.detector
                );
            }
            if c.leaks.len() > 20 {
                println!("  … {} more in anonymize-report.json", c.leaks.len() - 20);
            }
        }
    }
    println!("report: {}", a.output.join("anonymize-report.json").display());
    if leaks_total > 0 {
        eprintln!("error: {leaks_total} leaks: faces the export left visible (see the report); fix the face tracks or widen --margin");
        return Ok(ExitCode::from(1));
    }
    Ok(ExitCode::SUCCESS)
}
