//! Where `footing eval`'s folder mode finds and writes files: TrackEval's
//! `MotChallenge2DBox` dataset config (`GT_FOLDER`, `TRACKERS_FOLDER`, `SKIP_SPLIT_FOL`,
//! `TRACKER_SUB_FOLDER`, `GT_LOC_FORMAT`, `SEQMAP_FILE`/`SEQMAP_FOLDER`, `OUTPUT_FOLDER`,
//! `OUTPUT_SUB_FOLDER`) resolved as `mot_challenge_2d_box.py` resolves it, so that layouts
//! made for TrackEval — MOTChallenge's, DanceTrack's and SportsMOT's flat ones — read as they are.

use std::path::{Path, PathBuf};

use super::folder::FolderError;
use crate::formats::mot::MotBenchmark;

/// TrackEval's default `GT_LOC_FORMAT`.
pub const DEFAULT_GT_LOC_FORMAT: &str = "{gt_folder}/{seq}/gt/gt.txt";

/// The folders of one evaluation, resolved.
#[derive(Clone, Debug, PartialEq)]
pub struct Layout {
    /// `GT_FOLDER/<bench>-<split>` (`GT_FOLDER` itself with `SKIP_SPLIT_FOL`): the sequences'
    /// folders, each with its `seqinfo.ini`.
    pub gt_dir: PathBuf,
    /// The same below `TRACKERS_FOLDER`: one folder per tracker.
    pub trackers_dir: PathBuf,
    pub seqmap: PathBuf,
    gt_loc_format: String,
    /// `gt_dir` as TrackEval's `gt_fol` string: ending in a separator where the split folder is
    /// skipped (`os.path.join(GT_FOLDER, '')`), which a `GT_LOC_FORMAT` may lean on.
    gt_fol: String,
    tracker_sub_folder: String,
    output: Option<(PathBuf, String)>,
}

/// What TrackEval's dataset config says (each field its default when not given).
#[derive(Clone, Debug)]
pub struct LayoutConfig<'a> {
    pub gt_folder: &'a Path,
    pub trackers_folder: &'a Path,
    pub benchmark: &'a str,
    pub split: &'a str,
    pub skip_split_folder: bool,
    pub seqmap_file: Option<&'a Path>,
    pub seqmap_folder: Option<&'a Path>,
    pub gt_loc_format: Option<&'a str>,
    pub tracker_sub_folder: Option<&'a str>,
    pub output_folder: Option<&'a Path>,
    pub output_sub_folder: Option<&'a str>,
}

impl<'a> LayoutConfig<'a> {
    /// TrackEval's defaults for everything but the two folders, the benchmark and the split.
    pub fn defaults(gt_folder: &'a Path, trackers_folder: &'a Path, benchmark: &'a str, split: &'a str) -> Self {
        LayoutConfig {
            gt_folder,
            trackers_folder,
            benchmark,
            split,
            skip_split_folder: false,
            seqmap_file: None,
            seqmap_folder: None,
            gt_loc_format: None,
            tracker_sub_folder: None,
            output_folder: None,
            output_sub_folder: None,
        }
    }
}

impl Layout {
    pub fn new(c: &LayoutConfig) -> Result<Layout, FolderError> {
        let set = format!("{}-{}", c.benchmark, c.split);
        // `os.path.join(folder, '')` with SKIP_SPLIT_FOL: the folder itself.
        let split = |folder: &Path| if c.skip_split_folder { folder.to_path_buf() } else { folder.join(&set) };
        // The seqmap's default is below GT_FOLDER itself, split folder or not.
        let seqmap = match (c.seqmap_file, c.seqmap_folder) {
            (Some(file), _) => file.to_path_buf(),
            (None, Some(folder)) => folder.join(format!("{set}.txt")),
            (None, None) => c.gt_folder.join("seqmaps").join(format!("{set}.txt")),
        };
        let gt_loc_format = c.gt_loc_format.unwrap_or(DEFAULT_GT_LOC_FORMAT).to_string();
        // A bad format fails before anything is read, as TrackEval's first `format` call does.
        python_format(&gt_loc_format, "", "")?;
        let gt_dir = split(c.gt_folder);
        let mut gt_fol = gt_dir.to_string_lossy().into_owned();
        if c.skip_split_folder && !gt_fol.ends_with(std::path::MAIN_SEPARATOR) {
            gt_fol.push(std::path::MAIN_SEPARATOR);
        }
        Ok(Layout {
            gt_dir,
            gt_fol,
            trackers_dir: split(c.trackers_folder),
            seqmap,
            gt_loc_format,
            tracker_sub_folder: c.tracker_sub_folder.unwrap_or("data").to_string(),
            output: c.output_folder.map(|f| (f.to_path_buf(), c.output_sub_folder.unwrap_or("").to_string())),
        })
    }

    /// A sequence's ground truth: `GT_LOC_FORMAT` with `{gt_folder}` and `{seq}` filled in.
    pub fn gt_file(&self, seq: &str) -> PathBuf {
        if self.gt_loc_format == DEFAULT_GT_LOC_FORMAT {
            return self.gt_dir.join(seq).join("gt").join("gt.txt");
        }
        PathBuf::from(python_format(&self.gt_loc_format, &self.gt_fol, seq).expect("checked in Layout::new"))
    }

    /// A sequence's `seqinfo.ini` (always beside the sequence's folder, whatever `GT_LOC_FORMAT` says).
    pub fn seqinfo(&self, seq: &str) -> PathBuf {
        self.gt_dir.join(seq).join("seqinfo.ini")
    }

    /// `TRACKERS_FOLDER[/<bench>-<split>]/<tracker>/<TRACKER_SUB_FOLDER>/<seq>.txt`.
    pub fn tracker_file(&self, tracker: &str, seq: &str) -> PathBuf {
        let dir = self.trackers_dir.join(tracker);
        let dir = if self.tracker_sub_folder.is_empty() { dir } else { dir.join(&self.tracker_sub_folder) };
        dir.join(format!("{seq}.txt"))
    }

    /// The tracker file's name as TrackEval's "Tracker file not found" names it.
    pub fn tracker_file_name(&self, tracker: &str, seq: &str) -> String {
        format!("{tracker}/{}/{seq}.txt", self.tracker_sub_folder)
    }

    /// Where the result files of `tracker` go: `OUTPUT_FOLDER/<tracker>/<OUTPUT_SUB_FOLDER>`, if
    /// result files were asked for. Names that would leave OUTPUT_FOLDER are refused.
    pub fn output_dir(&self, tracker: &str) -> Option<Result<PathBuf, FolderError>> {
        let (dir, sub) = self.output.as_ref()?;
        Some(below(dir, tracker, "tracker").and_then(|d| below(&d, sub, "OUTPUT_SUB_FOLDER")))
    }
}

/// `dir/name` if `name` stays below `dir` (no `..`, no root): the result files must not land
/// anywhere a tracker's or a sub-folder's name points.
fn below(dir: &Path, name: &str, what: &str) -> Result<PathBuf, FolderError> {
    use std::path::Component;
    let stays = Path::new(name).components().all(|c| matches!(c, Component::Normal(_) | Component::CurDir));
    if !stays {
        return Err(FolderError::Setting(format!("{what} {name:?}: a name that leaves {}, so no result files are written for it", dir.display())));
    }
    Ok(if name.is_empty() { dir.to_path_buf() } else { dir.join(name) })
}

/// Python's `str.format(gt_folder=…, seq=…)` for the two fields TrackEval passes; `{{` and `}}`
/// are braces. Any other field is the KeyError Python would raise, said plainly.
fn python_format(format: &str, gt_folder: &str, seq: &str) -> Result<String, FolderError> {
    let mut out = String::with_capacity(format.len() + gt_folder.len() + seq.len());
    let mut rest = format;
    while let Some(k) = rest.find(['{', '}']) {
        out.push_str(&rest[..k]);
        let tail = &rest[k..];
        if let Some(t) = tail.strip_prefix("{{").or_else(|| tail.strip_prefix("}}")) {
            out.push_str(&tail[..1]);
            rest = t;
        } else if let Some(t) = tail.strip_prefix("{gt_folder}") {
            out.push_str(gt_folder);
            rest = t;
        } else if let Some(t) = tail.strip_prefix("{seq}") {
            out.push_str(seq);
            rest = t;
        } else {
            let field = tail.find('}').map_or(tail, |e| &tail[..=e]);
            return Err(FolderError::Setting(format!(
                "GT_LOC_FORMAT {format:?}: {field:?} is neither {{gt_folder}} nor {{seq}} (the only fields TrackEval fills in)"
            )));
        }
    }
    out.push_str(rest);
    Ok(out)
}

/// The ground-truth rule TrackEval applies in folder mode: its preprocessing unless
/// `DO_PREPROC` is off or the benchmark is exactly `MOT15`, MOT20's extra distractor class for
/// exactly `MOT20` (`mot_challenge_2d_box.py` compares the names as given, case and all).
pub fn trackeval_rule(benchmark: &str, do_preproc: bool) -> MotBenchmark {
    match benchmark {
        _ if !do_preproc => MotBenchmark::Mot15,
        "MOT15" => MotBenchmark::Mot15,
        "MOT20" => MotBenchmark::Mot20,
        "MOT16" => MotBenchmark::Mot16,
        _ => MotBenchmark::Mot17,
    }
}

/// A TrackEval boolean setting on the command line: exactly `True` or `False` (its
/// `update_config` refuses anything else); Footing's own spelling also takes `true`/`false`.
pub fn parse_bool(s: &str) -> Result<bool, String> {
    match s {
        "True" | "true" => Ok(true),
        "False" | "false" => Ok(false),
        _ => Err(format!("{s:?}: must be True or False (as TrackEval's command line)")),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn config<'a>(gt: &'a Path, tr: &'a Path) -> LayoutConfig<'a> {
        LayoutConfig::defaults(gt, tr, "MOT17", "train")
    }

    #[test]
    fn the_default_layout_is_motchallenges() {
        let (gt, tr) = (Path::new("g"), Path::new("t"));
        let l = Layout::new(&config(gt, tr)).unwrap();
        assert_eq!(l.gt_file("S"), Path::new("g/MOT17-train/S/gt/gt.txt"));
        assert_eq!(l.seqinfo("S"), Path::new("g/MOT17-train/S/seqinfo.ini"));
        assert_eq!(l.tracker_file("X", "S"), Path::new("t/MOT17-train/X/data/S.txt"));
        assert_eq!(l.seqmap, Path::new("g/seqmaps/MOT17-train.txt"));
        assert!(l.output_dir("X").is_none());
    }

    /// DanceTrack's and SportsMOT's command lines: `--SKIP_SPLIT_FOL True --TRACKER_SUB_FOLDER ''`.
    #[test]
    fn a_flat_layout_skips_the_split_folder_and_the_sub_folder() {
        let (gt, tr) = (Path::new("dancetrack/val"), Path::new("out/val"));
        let c = LayoutConfig { skip_split_folder: true, tracker_sub_folder: Some(""), seqmap_file: Some(Path::new("val_seqmap.txt")), ..config(gt, tr) };
        let l = Layout::new(&c).unwrap();
        assert_eq!(l.gt_file("dancetrack0004"), Path::new("dancetrack/val/dancetrack0004/gt/gt.txt"));
        assert_eq!(l.tracker_file("ours", "dancetrack0004"), Path::new("out/val/ours/dancetrack0004.txt"));
        assert_eq!(l.seqmap, Path::new("val_seqmap.txt"));
        // A format leaning on the separator TrackEval's flat `gt_fol` ends in.
        let leaning = LayoutConfig { gt_loc_format: Some("{gt_folder}{seq}.txt"), ..c };
        assert_eq!(Layout::new(&leaning).unwrap().gt_file("s1"), Path::new("dancetrack/val/s1.txt"));
        let folder = LayoutConfig { seqmap_folder: Some(Path::new("maps")), ..config(gt, tr) };
        assert_eq!(Layout::new(&folder).unwrap().seqmap, Path::new("maps/MOT17-train.txt"));
    }

    #[test]
    fn a_gt_location_format_fills_in_the_folder_and_the_sequence() {
        let (gt, tr) = (Path::new("g"), Path::new("t"));
        let c = LayoutConfig { gt_loc_format: Some("{gt_folder}/{seq}/{{x}}/gt_{seq}.txt"), ..config(gt, tr) };
        assert_eq!(Layout::new(&c).unwrap().gt_file("S"), Path::new("g/MOT17-train/S/{x}/gt_S.txt"));
        let bad = LayoutConfig { gt_loc_format: Some("{gt_folder}/{sequence}.txt"), ..config(gt, tr) };
        let e = Layout::new(&bad).unwrap_err().to_string();
        assert!(e.contains("\"{sequence}\""), "{e}");
    }

    #[test]
    fn result_files_stay_below_the_output_folder() {
        let (gt, tr, out) = (Path::new("g"), Path::new("t"), Path::new("o"));
        let c = LayoutConfig { output_folder: Some(out), output_sub_folder: Some("eval"), ..config(gt, tr) };
        let l = Layout::new(&c).unwrap();
        assert_eq!(l.output_dir("X").unwrap().unwrap(), Path::new("o/X/eval"));
        assert!(l.output_dir("../X").unwrap().is_err());
        let up = LayoutConfig { output_sub_folder: Some("../../etc"), ..c };
        assert!(Layout::new(&up).unwrap().output_dir("X").unwrap().is_err());
    }

    #[test]
    fn the_rule_follows_trackevals_exact_benchmark_names() {
        assert_eq!(trackeval_rule("MOT15", true), MotBenchmark::Mot15);
        assert_eq!(trackeval_rule("MOT20", true), MotBenchmark::Mot20);
        // TrackEval compares the names as given: these get MOT17's preprocessing.
        assert_eq!(trackeval_rule("mot20", true), MotBenchmark::Mot17);
        assert_eq!(trackeval_rule("2D_MOT_2015", true), MotBenchmark::Mot17);
        assert_eq!(trackeval_rule("DanceTrack", true), MotBenchmark::Mot17);
        assert_eq!(trackeval_rule("MOT17", false), MotBenchmark::Mot15);
    }
}
