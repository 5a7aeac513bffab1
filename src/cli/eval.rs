use std::path::{Path, PathBuf};
use std::process::ExitCode;

use crate::eval::folder::{self, StageTimes};
use crate::eval::layout::{self, Layout, LayoutConfig};
use crate::eval::{self, SequenceResult};
use crate::formats::mot::{self, MotBenchmark};
use crate::formats::seqinfo::SeqInfo;

#[derive(clap::Args, Debug)]
// A setting given twice: the last one counts, as in TrackEval's argparse (`--tracker` adds up).
#[command(args_override_self = true)]
pub struct Args {
    /// Pairs of files: GT RESULTS [GT RESULTS …], each in MOT layout.
    #[arg(num_args = 2..)]
    pub files: Vec<PathBuf>,
    /// TrackEval's GT_FOLDER: `<gt>/<benchmark>-<split>/<seq>/{gt/gt.txt,seqinfo.ini}` and
    /// `<gt>/seqmaps/<benchmark>-<split>.txt`, as `run_mot_challenge.py` reads it (default, as
    /// TrackEval's, `data/gt/mot_challenge`, here below the current folder). Without file pairs
    /// `eval` reads folders; it takes TrackEval's own option names too (`--GT_FOLDER`,
    /// `--SPLIT_TO_EVAL`, …), so that its command lines paste as they are.
    #[arg(long, visible_alias = "GT_FOLDER", conflicts_with = "files")]
    pub gt_folder: Option<PathBuf>,
    /// TrackEval's TRACKERS_FOLDER: `<trackers>/<benchmark>-<split>/<tracker>/data/<seq>.txt`
    /// (default `data/trackers/mot_challenge`).
    #[arg(long, visible_alias = "TRACKERS_FOLDER", conflicts_with = "files")]
    pub trackers_folder: Option<PathBuf>,
    /// TrackEval's BENCHMARK (MOT15, MOT16, MOT17, MOT20, or another name such as Footing's
    /// own exports' `footing`, read by the MOT17 rule; compared as given, as TrackEval does).
    #[arg(long, visible_alias = "BENCHMARK", default_value = "MOT17")]
    pub benchmark: String,
    /// TrackEval's SPLIT_TO_EVAL (Footing's exports: `body` or `face`).
    #[arg(long, visible_alias = "SPLIT_TO_EVAL", default_value = "train")]
    pub split: String,
    /// TrackEval's TRACKERS_TO_EVAL (one or more, repeatable; default: every tracker folder).
    #[arg(long = "tracker", visible_alias = "TRACKERS_TO_EVAL", num_args = 1.., action = clap::ArgAction::Append, conflicts_with = "files")]
    pub trackers: Vec<String>,
    /// TrackEval's SEQMAP_FILE (default: `<gt>/seqmaps/<benchmark>-<split>.txt`).
    #[arg(long, visible_alias = "SEQMAP_FILE", conflicts_with = "files")]
    pub seqmap: Option<PathBuf>,
    /// TrackEval's SEQ_INFO on its command line: the sequences to evaluate instead of a
    /// seqmap's, each one's length from its `seqinfo.ini`.
    #[arg(long, visible_alias = "SEQ_INFO", num_args = 1.., value_name = "SEQ", conflicts_with = "files")]
    pub seq_info: Vec<String>,
    /// TrackEval's SEQMAP_FOLDER: where `<benchmark>-<split>.txt` is, if not `<gt>/seqmaps`.
    #[arg(long, visible_alias = "SEQMAP_FOLDER", value_name = "DIR", conflicts_with = "files")]
    pub seqmap_folder: Option<PathBuf>,
    /// TrackEval's SKIP_SPLIT_FOL: no `<benchmark>-<split>` folder below GT_FOLDER and
    /// TRACKERS_FOLDER (DanceTrack's and SportsMOT's layouts).
    #[arg(long, visible_alias = "SKIP_SPLIT_FOL", num_args = 0..=1, default_missing_value = "True", value_name = "True|False",
          value_parser = layout::parse_bool, conflicts_with = "files")]
    pub skip_split_folder: Option<bool>,
    /// TrackEval's TRACKER_SUB_FOLDER: the folder below each tracker's that holds `<seq>.txt`
    /// (default `data`; `''`: the tracker's folder itself).
    #[arg(long, visible_alias = "TRACKER_SUB_FOLDER", value_name = "SUB", conflicts_with = "files")]
    pub tracker_sub_folder: Option<String>,
    /// TrackEval's GT_LOC_FORMAT: where a sequence's ground truth is, with `{gt_folder}` and
    /// `{seq}` (default `{gt_folder}/{seq}/gt/gt.txt`).
    #[arg(long, visible_alias = "GT_LOC_FORMAT", value_name = "FORMAT", conflicts_with = "files")]
    pub gt_loc_format: Option<String>,
    /// TrackEval's DO_PREPROC: `False` keeps every ground-truth class and no tracker box is
    /// removed for matching a distractor (zero-marked rows still go), as MOT15's rule.
    #[arg(long, visible_alias = "DO_PREPROC", value_name = "True|False", value_parser = layout::parse_bool, conflicts_with = "files")]
    pub do_preproc: Option<bool>,
    /// TrackEval's METRICS: which of HOTA, CLEAR, Identity and VACE the printed tables and result
    /// files show (Count always; default the first three). `--json` has HOTA, CLEAR and Identity
    /// whatever this says, and VACE when it is named.
    #[arg(long, visible_alias = "METRICS", num_args = 1.., value_name = "METRIC", conflicts_with = "files")]
    pub metrics: Vec<String>,
    /// TrackEval's CLASSES_TO_EVAL: `pedestrian`, the only class it evaluates on MOTChallenge.
    #[arg(long, visible_alias = "CLASSES_TO_EVAL", num_args = 1.., value_name = "CLASS", conflicts_with = "files")]
    pub classes: Vec<String>,
    /// TrackEval's TRACKER_DISPLAY_NAMES: the names the printed tables give the trackers of
    /// `--tracker`, one each.
    #[arg(long, visible_alias = "TRACKER_DISPLAY_NAMES", num_args = 1.., value_name = "NAME", conflicts_with = "files")]
    pub tracker_display_names: Vec<String>,
    /// TrackEval's THRESHOLD for CLEAR and Identity: only its default, 0.5, is evaluated.
    #[arg(long, visible_alias = "THRESHOLD", hide = true, conflicts_with = "files")]
    pub threshold: Option<String>,
    /// TrackEval's INPUT_AS_ZIP: zipped results are not read (unzip them first).
    #[arg(long = "INPUT_AS_ZIP", hide = true, value_parser = layout::parse_bool, conflicts_with = "files")]
    pub input_as_zip: Option<bool>,
    /// TrackEval's OUTPUT_SUMMARY / OUTPUT_DETAILED: `False` leaves that result file out.
    #[arg(long = "OUTPUT_SUMMARY", hide = true, value_parser = layout::parse_bool, conflicts_with = "files")]
    pub output_summary: Option<bool>,
    #[arg(long = "OUTPUT_DETAILED", hide = true, value_parser = layout::parse_bool, conflicts_with = "files")]
    pub output_detailed: Option<bool>,
    /// TrackEval's PRINT_RESULTS / PRINT_ONLY_COMBINED: `False` prints no tables; `True` prints
    /// only each table's COMBINED row.
    #[arg(long = "PRINT_RESULTS", hide = true, value_parser = layout::parse_bool, conflicts_with = "files")]
    pub print_results: Option<bool>,
    #[arg(long = "PRINT_ONLY_COMBINED", hide = true, value_parser = layout::parse_bool, conflicts_with = "files")]
    pub print_only_combined: Option<bool>,
    /// TrackEval's OUTPUT_EMPTY_CLASSES: `False` prints and writes nothing for a tracker without boxes.
    #[arg(long = "OUTPUT_EMPTY_CLASSES", hide = true, value_parser = layout::parse_bool, conflicts_with = "files")]
    pub output_empty_classes: Option<bool>,
    /// TrackEval settings that change only its progress messages, plots and parallelism:
    /// accepted so that its command lines paste as they are, and without effect here.
    #[arg(long = "USE_PARALLEL", hide = true, action = clap::ArgAction::Append, conflicts_with = "files",
          aliases = ["NUM_PARALLEL_CORES", "BREAK_ON_ERROR", "RETURN_ON_ERROR", "LOG_ON_ERROR", "PRINT_CONFIG", "TIME_PROGRESS",
                     "DISPLAY_LESS_PROGRESS", "PLOT_CURVES"])]
    pub trackeval_console: Vec<String>,
    /// The ground-truth rule (default: the benchmark's in folder mode; none for file pairs,
    /// which only drop zero-marked GT rows).
    #[arg(long, value_name = "MOT15|MOT16|MOT17|MOT20", value_parser = super::import::parse_benchmark)]
    pub mot_benchmark: Option<MotBenchmark>,
    /// Print one JSON object with TrackEval's field names, per sequence and COMBINED.
    #[arg(long)]
    pub json: bool,
    /// Frames in each sequence (default: the last frame in either file; seqinfo.ini beside gt/ wins).
    #[arg(long)]
    pub frames: Option<usize>,
    /// Print where the time went (read and parse, preprocessing and IoU, each metric; summed
    /// over the threads) to stderr.
    #[arg(long)]
    pub timings: bool,
    /// Folder mode: also write TrackEval's `pedestrian_summary.txt` and `pedestrian_detailed.csv`
    /// to DIR/<tracker>/, as its OUTPUT_FOLDER (TrackEval writes them to the trackers' split
    /// folder when not told; Footing writes only where told).
    #[arg(long, visible_alias = "OUTPUT_FOLDER", value_name = "DIR", conflicts_with = "files")]
    pub output_folder: Option<PathBuf>,
    /// TrackEval's OUTPUT_SUB_FOLDER: the result files go to DIR/<tracker>/<SUB>/.
    #[arg(long, visible_alias = "OUTPUT_SUB_FOLDER", value_name = "SUB", requires = "output_folder")]
    pub output_sub_folder: Option<String>,
}

pub fn run(a: Args) -> super::CliResult {
    let clock = std::time::Instant::now();
    if a.files.is_empty() {
        // TrackEval's defaults, relative to where it runs: its own checkout's `data/`.
        let gt = a.gt_folder.clone().unwrap_or_else(|| PathBuf::from("data/gt/mot_challenge"));
        let trackers = a.trackers_folder.clone().unwrap_or_else(|| PathBuf::from("data/trackers/mot_challenge"));
        if a.gt_folder.is_none() && !gt.is_dir() {
            anyhow::bail!(
                "give pairs of files (GT RESULTS …) or TrackEval's folders (--gt-folder DIR --trackers-folder DIR); its default GT_FOLDER, {}, is not here",
                gt.display()
            );
        }
        return run_folders(&a, &gt, &trackers, clock);
    }
    if !a.files.len().is_multiple_of(2) {
        anyhow::bail!("eval takes pairs GT RESULTS; got {} paths", a.files.len());
    }
    let mut results = Vec::new();
    let mut times = StageTimes::default();
    for pair in a.files.chunks(2) {
        let (gt_path, tr_path) = (&pair[0], &pair[1]);
        let read = std::time::Instant::now();
        let gt = mot::MotReader::new(mot::Reading::TrackEval).read::<mot::BoxRow>(gt_path)?;
        let tr = mot::MotReader::new(mot::Reading::TrackEval).read::<mot::BoxRow>(tr_path)?;
        times.read += read.elapsed();
        let info = gt_path.parent().and_then(|p| p.parent()).map(|p| p.join("seqinfo.ini")).filter(|p| p.exists());
        let info = info.map(|p| SeqInfo::read(&p)).transpose()?;
        let frames = a.frames.or(info.as_ref().filter(|i| !i.missing.contains(&"seqLength")).map(|i| i.length as usize));
        let name = info.map(|i| i.name).unwrap_or_else(|| tr_path.file_stem().map_or("seq".into(), |s| s.to_string_lossy().into_owned()));
        let prepare = std::time::Instant::now();
        let data = eval::prepare_with(&gt, &tr, frames, a.mot_benchmark).map_err(|e| anyhow::anyhow!("{} vs {}: {e}", gt_path.display(), tr_path.display()))?;
        times.prepare += prepare.elapsed();
        results.push(eval::evaluate_timed(&name, &data, &mut times.metrics));
    }
    let combined = eval::combine(&results);
    if a.json {
        print_json(&results_json(&results, &combined))?;
    } else {
        println!("{:<24} {:>7} {:>7} {:>7} {:>7} {:>7} {:>6}", "sequence", "HOTA", "DetA", "AssA", "IDF1", "MOTA", "IDSW");
        for r in results.iter().chain(std::iter::once(&combined)) {
            let s = r.summary();
            let pct = |k: &str| 100.0 * s[k].as_f64().unwrap_or(0.0);
            println!(
                "{:<24} {:>7.3} {:>7.3} {:>7.3} {:>7.3} {:>7.3} {:>6}",
                r.name,
                pct("HOTA"),
                pct("DetA"),
                pct("AssA"),
                pct("IDF1"),
                pct("MOTA"),
                s["IDSW"]
            );
        }
        for r in &results {
            for e in &r.idsw_events {
                let takeover = if e.takeover { "  (ID takeover)" } else { "" };
                println!("IDSW {}  frame {:>6}  person {:>4}  {:>4} → {:<4}{takeover}", r.name, e.frame, e.person, e.from, e.to);
            }
        }
    }
    if a.timings {
        eprintln!("{}", times.describe(clock.elapsed()));
    }
    Ok(ExitCode::SUCCESS)
}

fn results_json<'a>(results: &'a [SequenceResult], combined: &'a SequenceResult) -> eval::Json<'a> {
    let mut out: Vec<(&str, eval::Json)> = results.iter().map(|r| (r.name.as_str(), r.json())).collect();
    out.push(("COMBINED", combined.json()));
    eval::Json::Map(out)
}

/// `json` pretty-printed to stdout, written as it is serialized.
fn print_json(json: &eval::Json) -> anyhow::Result<()> {
    use std::io::Write;
    let mut out = std::io::BufWriter::with_capacity(1 << 16, std::io::stdout().lock());
    serde_json::to_writer_pretty(&mut out, json)?;
    writeln!(out)?;
    out.flush()?;
    Ok(())
}

/// TrackEval's `run_mot_challenge.py` layout: the options as its config, the evaluation in
/// `eval::folder`, its tables or JSON printed here.
fn run_folders(a: &Args, gt: &Path, trackers: &Path, clock: std::time::Instant) -> super::CliResult {
    let layout = Layout::new(&LayoutConfig {
        skip_split_folder: a.skip_split_folder.unwrap_or(false),
        seqmap_file: a.seqmap.as_deref(),
        seqmap_folder: a.seqmap_folder.as_deref(),
        gt_loc_format: a.gt_loc_format.as_deref(),
        tracker_sub_folder: a.tracker_sub_folder.as_deref(),
        output_folder: a.output_folder.as_deref(),
        output_sub_folder: a.output_sub_folder.as_deref(),
        ..LayoutConfig::defaults(gt, trackers, &a.benchmark, &a.split)
    })?;
    let config = folder::Config {
        benchmark: a.benchmark.clone(),
        trackers: a.trackers.clone(),
        seq_info: a.seq_info.clone(),
        do_preproc: a.do_preproc,
        mot_benchmark: a.mot_benchmark,
        metrics: a.metrics.clone(),
        classes: a.classes.clone(),
        tracker_display_names: a.tracker_display_names.clone(),
        threshold: a.threshold.clone(),
        input_as_zip: a.input_as_zip,
        output_summary: a.output_summary,
        output_detailed: a.output_detailed,
        print_results: a.print_results,
        print_only_combined: a.print_only_combined,
        output_empty_classes: a.output_empty_classes,
    };
    let settings = folder::Settings::check(&config)?;
    for w in &settings.warnings {
        eprintln!("warning: {w}");
    }
    let done = folder::evaluate(&layout, &settings)?;
    if a.json {
        let json = done.trackers.iter().map(|t| (t.name.as_str(), results_json(&t.results, &t.combined))).collect();
        print_json(&eval::Json::Map(json))?;
    } else {
        print!("{}", done.tables);
    }
    if a.timings {
        eprintln!("{}", done.times.describe(clock.elapsed()));
    }
    Ok(ExitCode::SUCCESS)
}
