use std::path::{Path, PathBuf};
use std::process::ExitCode;

use crate::eval::trackeval_files;

use super::trackeval_layout::{self, Layout, LayoutConfig};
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
          value_parser = trackeval_layout::parse_bool, conflicts_with = "files")]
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
    #[arg(long, visible_alias = "DO_PREPROC", value_name = "True|False", value_parser = trackeval_layout::parse_bool, conflicts_with = "files")]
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
    #[arg(long = "INPUT_AS_ZIP", hide = true, value_parser = trackeval_layout::parse_bool, conflicts_with = "files")]
    pub input_as_zip: Option<bool>,
    /// TrackEval's OUTPUT_SUMMARY / OUTPUT_DETAILED: `False` leaves that result file out.
    #[arg(long = "OUTPUT_SUMMARY", hide = true, value_parser = trackeval_layout::parse_bool, conflicts_with = "files")]
    pub output_summary: Option<bool>,
    #[arg(long = "OUTPUT_DETAILED", hide = true, value_parser = trackeval_layout::parse_bool, conflicts_with = "files")]
    pub output_detailed: Option<bool>,
    /// TrackEval's PRINT_RESULTS / PRINT_ONLY_COMBINED: `False` prints no tables; `True` prints
    /// only each table's COMBINED row.
    #[arg(long = "PRINT_RESULTS", hide = true, value_parser = trackeval_layout::parse_bool, conflicts_with = "files")]
    pub print_results: Option<bool>,
    #[arg(long = "PRINT_ONLY_COMBINED", hide = true, value_parser = trackeval_layout::parse_bool, conflicts_with = "files")]
    pub print_only_combined: Option<bool>,
    /// TrackEval's OUTPUT_EMPTY_CLASSES: `False` prints and writes nothing for a tracker without boxes.
    #[arg(long = "OUTPUT_EMPTY_CLASSES", hide = true, value_parser = trackeval_layout::parse_bool, conflicts_with = "files")]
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

/// Time per stage, summed over sequences (and so over threads in folder mode).
#[derive(Default)]
struct StageTimes {
    read: std::time::Duration,
    prepare: std::time::Duration,
    metrics: eval::MetricTimes,
}

impl StageTimes {
    fn add(&mut self, o: &StageTimes) {
        self.read += o.read;
        self.prepare += o.prepare;
        self.metrics.hota += o.metrics.hota;
        self.metrics.clear += o.metrics.clear;
        self.metrics.identity += o.metrics.identity;
    }

    fn print(&self, wall: std::time::Duration) {
        let ms = |d: std::time::Duration| d.as_secs_f64() * 1e3;
        eprintln!(
            "wall {:.1} ms; summed over threads: read+parse {:.1} ms, preprocess+IoU {:.1} ms, HOTA {:.1} ms, CLEAR {:.1} ms, Identity {:.1} ms",
            ms(wall),
            ms(self.read),
            ms(self.prepare),
            ms(self.metrics.hota),
            ms(self.metrics.clear),
            ms(self.metrics.identity)
        );
    }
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
        let gt = mot::read_as::<mot::BoxRow>(gt_path, mot::Reading::TrackEval)?;
        let tr = mot::read_as::<mot::BoxRow>(tr_path, mot::Reading::TrackEval)?;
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
        times.print(clock.elapsed());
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

/// The sequences a TrackEval seqmap lists: a CSV whose first row is a header; rows with an
/// empty first cell are skipped.
fn read_seqmap(path: &Path) -> anyhow::Result<Vec<String>> {
    let text = std::fs::read_to_string(path).map_err(|e| anyhow::anyhow!("{}: {e} (no seqmap found)", path.display()))?;
    Ok(text.lines().skip(1).filter_map(|l| l.split(',').next().map(str::trim)).filter(|s| !s.is_empty()).map(str::to_string).collect())
}

/// `f` over `items` on `threads` threads, the heaviest (`weight`) started first; results in
/// the items' order, each thread's stage times added to `times`.
fn parallel_map<T: Sync, R: Send, W: Ord>(
    items: &[T],
    threads: usize,
    weight: impl Fn(&T) -> W,
    times: &std::sync::Mutex<StageTimes>,
    f: impl Fn(&T, &mut StageTimes) -> R + Sync,
) -> Vec<R> {
    let mut order: Vec<usize> = (0..items.len()).collect();
    order.sort_by_cached_key(|&i| std::cmp::Reverse(weight(&items[i])));
    let next = std::sync::atomic::AtomicUsize::new(0);
    let slots: Vec<std::sync::Mutex<Option<R>>> = items.iter().map(|_| std::sync::Mutex::new(None)).collect();
    std::thread::scope(|s| {
        for _ in 0..threads.max(1) {
            s.spawn(|| {
                let mut mine = StageTimes::default();
                while let Some(&i) = order.get(next.fetch_add(1, std::sync::atomic::Ordering::Relaxed)) {
                    let r = f(&items[i], &mut mine);
                    *slots[i].lock().expect("slot") = Some(r);
                }
                times.lock().expect("times").add(&mine);
            });
        }
    });
    slots.into_iter().map(|s| s.into_inner().expect("slot").expect("every item ran")).collect()
}

/// The sequences' ground truths, each distinct one parsed and preprocessed once, by whichever
/// thread of the evaluation's pool meets it first: MOT16/17 ship a sequence's `gt.txt` once per
/// public detector (MOT17-02-DPM, -FRCNN and -SDP hold the same bytes), and every tracker is
/// scored against the same ones. Files are read in pieces, never whole (fresh memory costs a
/// page fault per 4 KiB), and there is no reading phase before the pool: a file of the size and
/// length of an earlier one (its leader) is compared with it while the leader is parsed, and
/// then shares the leader's preparation or is prepared itself.
struct Truths {
    files: Vec<PathBuf>,
    lengths: Vec<usize>,
    /// Sizes on disk, for the order of work (0 where unreadable).
    sizes: Vec<u64>,
    /// For each sequence the first earlier one of its size and length, if any.
    leader: Vec<Option<usize>>,
    /// Whether a sequence's file holds exactly its leader's bytes: set by the leader's
    /// preparation, before that is done.
    same_as_leader: Vec<std::sync::OnceLock<bool>>,
    /// Each sequence's own preparation, made once by whoever needs it first (others wait for
    /// it); `None` where the file could not be read or parsed: [`evaluate_sequence`] reads it
    /// again to report that in its turn.
    prepared: Vec<std::sync::OnceLock<Option<Result<eval::GroundTruth, String>>>>,
    rule: MotBenchmark,
}

impl Truths {
    fn new(files: Vec<PathBuf>, lengths: Vec<usize>, rule: MotBenchmark) -> Truths {
        let n = files.len();
        let sizes: Vec<Option<u64>> = files.iter().map(|f| std::fs::metadata(f).ok().map(|m| m.len())).collect();
        let leader = (0..n).map(|i| sizes[i].and_then(|size| (0..i).find(|&j| sizes[j] == Some(size) && lengths[j] == lengths[i]))).collect();
        Truths {
            files,
            lengths,
            sizes: sizes.iter().map(|s| s.unwrap_or(0)).collect(),
            leader,
            same_as_leader: (0..n).map(|_| std::sync::OnceLock::new()).collect(),
            prepared: (0..n).map(|_| std::sync::OnceLock::new()).collect(),
            rule,
        }
    }

    /// The sequences whose ground truth is surely needed on its own: those without a leader,
    /// not prepared yet.
    fn pending(&self) -> impl Iterator<Item = usize> + '_ {
        (0..self.files.len()).filter(|&i| self.leader[i].is_none() && self.prepared[i].get().is_none())
    }

    /// Sequence `seq`'s own ground truth, parsed and preprocessed (once; whoever comes second
    /// waits for the first). The files that may repeat it (`seq` their leader) are compared
    /// with it as it is read, so that it is read once.
    fn prepare(&self, seq: usize, times: &mut StageTimes) -> Option<&Result<eval::GroundTruth, String>> {
        self.prepared[seq]
            .get_or_init(|| {
                let clock = std::time::Instant::now();
                let followers: Vec<usize> = (0..self.files.len()).filter(|&i| self.leader[i] == Some(seq)).collect();
                let mut alike: Vec<(usize, std::fs::File)> =
                    followers.iter().filter_map(|&i| std::fs::File::open(&self.files[i]).ok().map(|f| (i, f))).collect();
                let mut theirs = Vec::new();
                let rows = mot::read_pieces_seen_by::<mot::BoxRow>(&self.files[seq], GT_READING, |piece| {
                    theirs.resize(piece.len(), 0);
                    alike.retain_mut(|(_, f)| read_fully(f, &mut theirs).is_ok_and(|n| theirs[..n] == *piece));
                })
                .ok();
                // Alike to the end only if read to the end (no error stopped the reading) and
                // ending there too.
                alike.retain_mut(|(_, f)| rows.is_some() && read_fully(f, &mut [0u8]).is_ok_and(|n| n == 0));
                for i in followers {
                    _ = self.same_as_leader[i].set(alike.iter().any(|a| a.0 == i));
                }
                times.read += clock.elapsed();
                let clock = std::time::Instant::now();
                let gt = rows.map(|r| eval::GroundTruth::new(&r, self.lengths[seq], Some(self.rule)));
                times.prepare += clock.elapsed();
                gt
            })
            .as_ref()
    }

    /// Sequence `seq`'s ground truth: its leader's if the bytes are the same (known once the
    /// leader is prepared), else its own.
    fn of(&self, seq: usize, times: &mut StageTimes) -> Option<&Result<eval::GroundTruth, String>> {
        if let Some(first) = self.leader[seq] {
            let theirs = self.prepare(first, times);
            if self.same_as_leader[seq].get() == Some(&true) {
                return theirs;
            }
        }
        self.prepare(seq, times)
    }
}

/// Fill `buf` from `r` unless the end comes first; how many bytes were read.
fn read_fully(r: &mut impl std::io::Read, buf: &mut [u8]) -> std::io::Result<usize> {
    let mut at = 0;
    while at < buf.len() {
        match r.read(&mut buf[at..]) {
            Ok(0) => break,
            Ok(k) => at += k,
            Err(e) if e.kind() == std::io::ErrorKind::Interrupted => {}
            Err(e) => return Err(e),
        }
    }
    Ok(at)
}

/// How the folder mode reads ground truth and tracker files: as TrackEval's reader, refusing
/// what stops it (a blank line; fewer columns than it indexes: the class in ground truth, the
/// confidence in tracker files).
const GT_READING: mot::Reading = mot::Reading::TrackEvalFolder { min_columns: 8 };
const TRACKER_READING: mot::Reading = mot::Reading::TrackEvalFolder { min_columns: 7 };

/// The frame count a sequence's `seqinfo.ini` gives, which TrackEval needs for every sequence
/// of the seqmap (and checks for all of them before anything else).
fn sequence_length(layout: &Layout, seq: &str) -> anyhow::Result<usize> {
    let ini = layout.seqinfo(seq);
    if !ini.exists() {
        anyhow::bail!("{}: ini file does not exist (TrackEval needs seqLength for every sequence of the seqmap)", ini.display());
    }
    let info = SeqInfo::read(&ini)?;
    if info.missing.contains(&"seqLength") {
        anyhow::bail!("{}: no seqLength", ini.display());
    }
    Ok(info.length as usize)
}

/// One sequence of a tracker, read and evaluated; errors name the file. `gt` gives the
/// sequence's ground truth prepared, if its file could be read — asked for once the tracker's
/// file is read, as another thread may be preparing it meanwhile.
fn evaluate_sequence<'g>(
    layout: &Layout,
    tracker: &str,
    seq: &str,
    length: usize,
    gt: impl FnOnce(&mut StageTimes) -> Option<&'g Result<eval::GroundTruth, String>>,
    scoring: Scoring,
    times: &mut StageTimes,
) -> anyhow::Result<SequenceResult> {
    let Scoring { rule, vace } = scoring;
    let read = std::time::Instant::now();
    let tracker_file = layout.tracker_file(tracker, seq);
    let tr = if tracker_file.exists() {
        mot::read_pieces_by::<mot::BoxRow>(&tracker_file, TRACKER_READING).map_err(anyhow::Error::from)
    } else {
        Err(anyhow::anyhow!("Tracker file not found: {} ({})", layout.tracker_file_name(tracker, seq), tracker_file.display()))
    };
    times.read += read.elapsed();
    // The ground truth's errors first, as TrackEval reads it first.
    let gt_file = layout.gt_file(seq);
    let reread;
    let gt = match gt(times) {
        Some(prepared) => prepared,
        None => {
            reread = eval::GroundTruth::new(&mot::read_as::<mot::BoxRow>(&gt_file, GT_READING)?, length, Some(rule));
            &reread
        }
    };
    let tr = tr?;
    let prepare = std::time::Instant::now();
    let data = gt
        .as_ref()
        .map_err(String::clone)
        .and_then(|g| g.against(&tr))
        .map_err(|e| anyhow::anyhow!("{} vs {}: {e}", gt_file.display(), tracker_file.display()))?;
    drop(tr);
    times.prepare += prepare.elapsed();
    let result = eval::evaluate_timed(seq, &data, &mut times.metrics);
    Ok(if vace { result.with_vace(&data) } else { result })
}

/// How a sequence is scored: the ground truth's preprocessing rule, and whether VACE runs too.
#[derive(Clone, Copy)]
struct Scoring {
    rule: MotBenchmark,
    vace: bool,
}

/// Work for the threads of [`run_folders`]: ground truths to prepare (first, so that no
/// evaluation waits long for one), then sequences to evaluate.
enum Job {
    Prepare(usize),
    Evaluate(usize),
}

/// TrackEval's `run_mot_challenge.py` layout, every tracker, sequences on all cores.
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
    let settings = Settings::check(a)?;
    let vace = settings.metrics.contains(&"VACE");
    let seqs = if a.seq_info.is_empty() { read_seqmap(&layout.seqmap)? } else { a.seq_info.clone() };
    // DO_PREPROC False is no preprocessing, whatever the benchmark or `--mot-benchmark` says.
    let do_preproc = a.do_preproc.unwrap_or(true);
    let rule = a.mot_benchmark.filter(|_| do_preproc).unwrap_or_else(|| trackeval_layout::trackeval_rule(&a.benchmark, do_preproc));
    let names: Vec<String> = if a.trackers.is_empty() {
        let mut n: Vec<String> = std::fs::read_dir(&layout.trackers_dir)
            .map_err(|e| anyhow::anyhow!("{}: {e}", layout.trackers_dir.display()))?
            .flatten()
            .filter(|e| e.path().is_dir())
            .map(|e| e.file_name().to_string_lossy().into_owned())
            .collect();
        n.sort();
        n
    } else {
        a.trackers.clone()
    };
    if names.is_empty() {
        anyhow::bail!("{}: no tracker folders", layout.trackers_dir.display());
    }
    let threads = std::thread::available_parallelism().map_or(1, |n| n.get()).min(seqs.len().max(1));
    // Each tracker's results, for `--json` at the end.
    let mut all: Vec<(&str, Vec<SequenceResult>, SequenceResult)> = Vec::new();
    let mut tables = String::new();
    let times = std::sync::Mutex::new(StageTimes::default());
    let lengths = seqs.iter().map(|seq| sequence_length(&layout, seq)).collect::<anyhow::Result<Vec<usize>>>()?;
    let gt_files: Vec<PathBuf> = seqs.iter().map(|seq| layout.gt_file(seq)).collect();
    let truths = Truths::new(gt_files, lengths, rule);
    for (t, name) in names.iter().enumerate() {
        // One pool and no barrier: the ground truths still to prepare (on the first tracker's
        // turn), then the sequences, each kind largest first so that the last to start is short.
        let mut jobs: Vec<Job> = truths.pending().map(Job::Prepare).collect();
        jobs.extend((0..seqs.len()).map(Job::Evaluate));
        let weight = |j: &Job| match *j {
            Job::Prepare(k) => (1, truths.sizes[k]),
            // The work of an evaluation grows with both files (matching, then the metrics over
            // every frame's ground truth and tracker boxes).
            Job::Evaluate(i) => (0, std::fs::metadata(layout.tracker_file(name, &seqs[i])).map_or(0, |m| m.len()) + truths.sizes[i]),
        };
        let done = parallel_map(&jobs, threads, weight, &times, |job, mine| match *job {
            Job::Prepare(k) => {
                truths.prepare(k, mine);
                None
            }
            Job::Evaluate(i) => Some(evaluate_sequence(&layout, name, &seqs[i], truths.lengths[i], |mine| truths.of(i, mine), Scoring { rule, vace }, mine)),
        });
        // The sequences' results in seqmap order; the first error in that order wins.
        let results = done.into_iter().flatten().collect::<anyhow::Result<Vec<SequenceResult>>>()?;
        let combined = eval::combine(&results);
        // OUTPUT_EMPTY_CLASSES False: nothing printed or written for a tracker without boxes
        // (its JSON stays).
        if settings.output_empty || combined.count.dets > 0 {
            if let Some(dir) = layout.output_dir(name) {
                write_trackeval_files(&dir?, &settings, &results, &combined)?;
            }
            if !a.json && settings.print {
                let shown = settings.display_names.get(t).unwrap_or(name);
                let rows: &[SequenceResult] = if settings.only_combined { &[] } else { &results };
                tables.push_str(&trackeval_tables(shown, &settings.metrics, rows, &combined));
            }
        }
        if a.json {
            all.push((name, results, combined));
        }
    }
    if a.json {
        print_json(&eval::Json::Map(all.iter().map(|(name, results, combined)| (*name, results_json(results, combined))).collect()))?;
    } else {
        print!("{tables}");
    }
    if a.timings {
        times.into_inner().expect("times").print(clock.elapsed());
    }
    Ok(ExitCode::SUCCESS)
}

/// TrackEval's evaluation and metric settings, checked as TrackEval checks them.
struct Settings {
    /// Of HOTA, CLEAR, Identity and VACE the ones asked for, in TrackEval's order.
    metrics: Vec<&'static str>,
    display_names: Vec<String>,
    summary: bool,
    detailed: bool,
    /// Print the tables at all; only their COMBINED rows.
    print: bool,
    only_combined: bool,
    output_empty: bool,
}

impl Settings {
    fn check(a: &Args) -> anyhow::Result<Settings> {
        // `run_mot_challenge.py` picks its metric classes by name, in its own order; a name it
        // has no class for selects nothing.
        let metrics: Vec<&'static str> = if a.metrics.is_empty() {
            trackeval_files::DEFAULT_METRICS.to_vec()
        } else {
            for m in a.metrics.iter().filter(|m| !trackeval_files::METRICS.contains(&m.as_str())) {
                eprintln!("warning: METRICS: {m:?} is none of HOTA, CLEAR, Identity, VACE (names as TrackEval spells them); TrackEval ignores it too");
            }
            trackeval_files::METRICS.into_iter().filter(|m| a.metrics.iter().any(|x| x == m)).collect()
        };
        anyhow::ensure!(!metrics.is_empty(), "METRICS: no metrics selected for evaluation (HOTA, CLEAR, Identity, VACE)");
        if let Some(c) = a.classes.iter().find(|c| !c.eq_ignore_ascii_case("pedestrian")) {
            anyhow::bail!("CLASSES_TO_EVAL: {c:?}: only the pedestrian class is valid on MOTChallenge (as TrackEval)");
        }
        if let Some(t) = &a.threshold {
            let ok = t.trim().parse::<f64>().is_ok_and(|x| x == 0.5);
            anyhow::ensure!(ok, "THRESHOLD {t}: footing evaluates CLEAR and Identity at TrackEval's default, 0.5, only");
        }
        anyhow::ensure!(a.input_as_zip != Some(true), "INPUT_AS_ZIP True: zipped ground truth and results are not read; unzip them first");
        if !a.tracker_display_names.is_empty() && a.tracker_display_names.len() != a.trackers.len() {
            anyhow::bail!(
                "TRACKER_DISPLAY_NAMES: {} names for {} trackers to evaluate: List of tracker files and tracker display names do not match (TrackEval's words)",
                a.tracker_display_names.len(),
                a.trackers.len()
            );
        }
        Ok(Settings {
            metrics,
            display_names: a.tracker_display_names.clone(),
            summary: a.output_summary.unwrap_or(true),
            detailed: a.output_detailed.unwrap_or(true),
            print: a.print_results.unwrap_or(true),
            only_combined: a.print_only_combined.unwrap_or(false),
            output_empty: a.output_empty_classes.unwrap_or(true),
        })
    }
}

/// TrackEval's two result files (those `settings` asks for) in `out`, each written whole or
/// not at all.
fn write_trackeval_files(out: &Path, settings: &Settings, results: &[SequenceResult], combined: &SequenceResult) -> anyhow::Result<()> {
    std::fs::create_dir_all(out).map_err(|e| anyhow::anyhow!("{}: {e}", out.display()))?;
    let m = &settings.metrics;
    let files = [
        ("pedestrian_summary.txt", settings.summary.then(|| trackeval_files::summary_txt(combined, m))),
        ("pedestrian_detailed.csv", settings.detailed.then(|| trackeval_files::detailed_csv(results, combined, m))),
    ];
    for (file, text) in files {
        let Some(text) = text else { continue };
        let path = out.join(file);
        crate::project::write_atomic(&path, text.as_bytes()).map_err(|e| anyhow::anyhow!("{}: {e}", path.display()))?;
    }
    Ok(())
}

/// TrackEval's printed summary: the tables of `metrics` and Count, sequences by name then
/// COMBINED, each cell as [`trackeval_files::summary_cell`] shows it.
fn trackeval_tables(tracker: &str, metrics: &[&str], results: &[SequenceResult], combined: &SequenceResult) -> String {
    let mut sorted: Vec<&SequenceResult> = results.iter().collect();
    sorted.sort_by(|a, b| a.name.cmp(&b.name));
    let mut out = String::new();
    for (metric, fields) in trackeval_files::SUMMARY_FIELDS.into_iter().filter(|(m, _)| trackeval_files::shown(m, metrics)) {
        out.push('\n');
        out.push_str(&format!("{:<35}", format!("{metric}: {tracker}-pedestrian")));
        for f in fields {
            out.push_str(&format!("{f:<10}"));
        }
        out.push('\n');
        for r in sorted.iter().copied().chain(std::iter::once(combined)) {
            let raw = r.raw();
            out.push_str(&format!("{:<35}", r.name));
            for f in fields {
                let cell = trackeval_files::summary_cell(&raw[metric][*f], f);
                out.push_str(&format!("{cell:<10}"));
            }
            out.push('\n');
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use crate::eval::trackeval_files::g5;

    /// A file of an earlier one's size and length is compared with it: equal ones share one
    /// preparation, one of the same size with other bytes (or another sequence length) gets its
    /// own, an unreadable one none.
    #[test]
    fn ground_truths_with_the_same_bytes_and_length_are_prepared_once() {
        let dir = tempfile::tempdir().unwrap();
        let file = |name: &str, text: &str| {
            let p = dir.path().join(name);
            std::fs::write(&p, text).unwrap();
            p
        };
        let a = "1,1,1,2,3,4,1,1,1\n";
        let files = vec![
            file("a", a),
            file("b", a),
            file("c", "2,1,1,2,3,4,1,1,1\n"),
            file("d", "1,1,1,2,3,4,1,1\n"),
            file("e", a),
            dir.path().join("none"),
            file("f", a),
        ];
        let truths = super::Truths::new(files, vec![10, 10, 10, 10, 10, 10, 11], crate::formats::mot::MotBenchmark::Mot17);
        assert_eq!(truths.pending().collect::<Vec<_>>(), [0, 3, 5, 6]);
        let mut times = super::StageTimes::default();
        // The leader's preparation compares the files of its size and length as it reads.
        truths.prepare(0, &mut times);
        let compared: Vec<Option<bool>> = (0..7).map(|i| truths.same_as_leader[i].get().copied()).collect();
        assert_eq!(compared, [None, Some(true), Some(false), None, Some(true), None, None]);
        let of: Vec<_> = (0..7).map(|i| truths.of(i, &mut times).map(|g| g as *const _)).collect();
        assert_eq!(of[1], of[0]);
        assert_eq!(of[4], of[0]);
        assert!(of[5].is_none());
        let own = [of[0], of[2], of[3], of[6]];
        assert!(own.iter().all(|p| p.is_some()) && (0..4).all(|x| (0..x).all(|y| own[x] != own[y])), "{own:?}");
        // Only those with bytes of their own were prepared.
        let prepared: Vec<usize> = (0..7).filter(|&i| truths.prepared[i].get().is_some()).collect();
        assert_eq!(prepared, [0, 2, 3, 5, 6]);
        // Over many pieces: equal, or differing in the last byte only.
        let long: String = (0..40_000).map(|k| format!("{},{},1,2,3,4,1,1,1\n", k / 20 + 1, k % 20 + 1)).collect();
        let last = format!("{}2\n", &long[..long.len() - 2]);
        let files = vec![file("long", &long), file("same", &long), file("last", &last)];
        let truths = super::Truths::new(files, vec![2000; 3], crate::formats::mot::MotBenchmark::Mot17);
        truths.prepare(0, &mut times);
        assert_eq!([1, 2].map(|i| truths.same_as_leader[i].get().copied()), [Some(true), Some(false)]);
    }

    #[test]
    fn five_significant_digits_as_python_prints_them() {
        for (x, want) in [
            (49.9146, "49.915"),
            (100.0, "100"),
            (0.5, "0.5"),
            (62.51234, "62.512"),
            (99.999999, "100"),
            (0.00012345, "0.00012345"),
            (123456.0, "1.2346e+05"),
            (-1.23456, "-1.2346"),
        ] {
            assert_eq!(g5(x), want, "{x}");
        }
    }
}
