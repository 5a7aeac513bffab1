//! TrackEval's folder evaluation (`run_mot_challenge.py`): the layout's seqmap, every tracker,
//! sequences on all cores, each distinct ground truth read and prepared once; its printed
//! tables and its result files. The CLI (`footing eval` without file pairs) parses the options
//! into a [`Config`] and prints what [`evaluate`] returns.

use std::path::{Path, PathBuf};

use super::layout::Layout;
use super::trackeval_files;
use crate::eval::{self, SequenceResult};
use crate::formats::FormatError;
use crate::formats::mot::{self, MotBenchmark};
use crate::formats::seqinfo::SeqInfo;

/// Why a folder evaluation stopped: a file of the layout (named), a reader's error (with its
/// file:line), or a setting TrackEval would refuse too (in its words where it has them).
#[derive(Debug, thiserror::Error)]
pub enum FolderError {
    #[error("{}: {cause}", path.display())]
    Io { path: PathBuf, cause: String },
    #[error(transparent)]
    Format(#[from] FormatError),
    #[error("{}: {cause} (no seqmap found)", path.display())]
    NoSeqmap { path: PathBuf, cause: String },
    #[error("{}: ini file does not exist (TrackEval needs seqLength for every sequence of the seqmap)", path.display())]
    NoSeqinfo { path: PathBuf },
    #[error("{}: no seqLength", path.display())]
    NoSeqLength { path: PathBuf },
    #[error("Tracker file not found: {name} ({})", path.display())]
    TrackerMissing { name: String, path: PathBuf },
    #[error("{}: no tracker folders", path.display())]
    NoTrackers { path: PathBuf },
    #[error("{} vs {}: {cause}", gt.display(), tracker.display())]
    Pair { gt: PathBuf, tracker: PathBuf, cause: String },
    /// A setting (METRICS, THRESHOLD, GT_LOC_FORMAT, …) that cannot be evaluated.
    #[error("{0}")]
    Setting(String),
}

fn io(path: &Path) -> impl Fn(std::io::Error) -> FolderError + '_ {
    move |e| FolderError::Io { path: path.to_path_buf(), cause: e.to_string() }
}

/// Time per stage, summed over sequences (and so over threads in folder mode).
#[derive(Default)]
pub struct StageTimes {
    pub read: std::time::Duration,
    pub prepare: std::time::Duration,
    pub metrics: eval::MetricTimes,
}

impl StageTimes {
    pub fn add(&mut self, o: &StageTimes) {
        self.read += o.read;
        self.prepare += o.prepare;
        self.metrics.hota += o.metrics.hota;
        self.metrics.clear += o.metrics.clear;
        self.metrics.identity += o.metrics.identity;
    }

    /// One line: the wall time given and each stage's sum.
    pub fn describe(&self, wall: std::time::Duration) -> String {
        let ms = |d: std::time::Duration| d.as_secs_f64() * 1e3;
        format!(
            "wall {:.1} ms; summed over threads: read+parse {:.1} ms, preprocess+IoU {:.1} ms, HOTA {:.1} ms, CLEAR {:.1} ms, Identity {:.1} ms",
            ms(wall),
            ms(self.read),
            ms(self.prepare),
            ms(self.metrics.hota),
            ms(self.metrics.clear),
            ms(self.metrics.identity)
        )
    }
}

/// The sequences a TrackEval seqmap lists: a CSV whose first row is a header; rows with an
/// empty first cell are skipped.
pub fn read_seqmap(path: &Path) -> Result<Vec<String>, FolderError> {
    let text = std::fs::read_to_string(path).map_err(|e| FolderError::NoSeqmap { path: path.to_path_buf(), cause: e.to_string() })?;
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
                let mut seen = |piece: &[u8]| {
                    theirs.resize(piece.len(), 0);
                    alike.retain_mut(|(_, f)| read_fully(f, &mut theirs).is_ok_and(|n| theirs[..n] == *piece));
                };
                let rows = mot::MotReader::new(GT_READING).seen_by(&mut seen).read::<mot::BoxRow>(&self.files[seq]).ok();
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
fn sequence_length(layout: &Layout, seq: &str) -> Result<usize, FolderError> {
    let ini = layout.seqinfo(seq);
    if !ini.exists() {
        return Err(FolderError::NoSeqinfo { path: ini });
    }
    let info = SeqInfo::read(&ini)?;
    if info.missing.contains(&"seqLength") {
        return Err(FolderError::NoSeqLength { path: ini });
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
) -> Result<SequenceResult, FolderError> {
    let Scoring { rule, vace } = scoring;
    let read = std::time::Instant::now();
    let tracker_file = layout.tracker_file(tracker, seq);
    let tr = if tracker_file.exists() {
        mot::MotReader::new(TRACKER_READING).in_pieces().read::<mot::BoxRow>(&tracker_file).map_err(FolderError::from)
    } else {
        Err(FolderError::TrackerMissing { name: layout.tracker_file_name(tracker, seq), path: tracker_file.clone() })
    };
    times.read += read.elapsed();
    // The ground truth's errors first, as TrackEval reads it first.
    let gt_file = layout.gt_file(seq);
    let reread;
    let gt = match gt(times) {
        Some(prepared) => prepared,
        None => {
            reread = eval::GroundTruth::new(&mot::MotReader::new(GT_READING).read::<mot::BoxRow>(&gt_file)?, length, Some(rule));
            &reread
        }
    };
    let tr = tr?;
    let prepare = std::time::Instant::now();
    let data = gt.as_ref().map_err(String::clone).and_then(|g| g.against(&tr)).map_err(|cause| FolderError::Pair {
        gt: gt_file.clone(),
        tracker: tracker_file.clone(),
        cause,
    })?;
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

/// What one tracker scored: each sequence of the seqmap, in its order, and COMBINED.
pub struct TrackerScores {
    pub name: String,
    pub results: Vec<SequenceResult>,
    pub combined: SequenceResult,
}

/// A folder evaluation: every tracker's scores, TrackEval's printed tables (as `settings` asks;
/// empty when it asks for none) and where the time went.
pub struct Evaluation {
    pub trackers: Vec<TrackerScores>,
    pub tables: String,
    pub times: StageTimes,
}

/// TrackEval's `run_mot_challenge.py` over `layout`: every tracker, sequences on all cores; the
/// result files written where `layout` has an output folder.
pub fn evaluate(layout: &Layout, settings: &Settings) -> Result<Evaluation, FolderError> {
    let vace = settings.metrics.contains(&"VACE");
    let seqs = match &settings.sequences {
        Some(s) => s.clone(),
        None => read_seqmap(&layout.seqmap)?,
    };
    let rule = settings.rule;
    let names: Vec<String> = if settings.trackers.is_empty() {
        let mut n: Vec<String> = std::fs::read_dir(&layout.trackers_dir)
            .map_err(io(&layout.trackers_dir))?
            .flatten()
            .filter(|e| e.path().is_dir())
            .map(|e| e.file_name().to_string_lossy().into_owned())
            .collect();
        n.sort();
        n
    } else {
        settings.trackers.clone()
    };
    if names.is_empty() {
        return Err(FolderError::NoTrackers { path: layout.trackers_dir.clone() });
    }
    let threads = std::thread::available_parallelism().map_or(1, |n| n.get()).min(seqs.len().max(1));
    let mut trackers = Vec::new();
    let mut tables = String::new();
    let times = std::sync::Mutex::new(StageTimes::default());
    let lengths = seqs.iter().map(|seq| sequence_length(layout, seq)).collect::<Result<Vec<usize>, FolderError>>()?;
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
            Job::Evaluate(i) => Some(evaluate_sequence(layout, name, &seqs[i], truths.lengths[i], |mine| truths.of(i, mine), Scoring { rule, vace }, mine)),
        });
        // The sequences' results in seqmap order; the first error in that order wins.
        let results = done.into_iter().flatten().collect::<Result<Vec<SequenceResult>, FolderError>>()?;
        let combined = eval::combine(&results);
        // OUTPUT_EMPTY_CLASSES False: nothing printed or written for a tracker without boxes
        // (its scores stay).
        if settings.output_empty || combined.count.dets > 0 {
            if let Some(dir) = layout.output_dir(name) {
                write_trackeval_files(&dir?, settings, &results, &combined)?;
            }
            if settings.print {
                let shown = settings.display_names.get(t).unwrap_or(name);
                let rows: &[SequenceResult] = if settings.only_combined { &[] } else { &results };
                tables.push_str(&trackeval_tables(shown, &settings.metrics, rows, &combined));
            }
        }
        trackers.push(TrackerScores { name: name.clone(), results, combined });
    }
    Ok(Evaluation { trackers, tables, times: times.into_inner().expect("times") })
}

/// TrackEval's settings as given (its config keys; `None`: not given), before they are checked.
#[derive(Clone, Debug, Default)]
pub struct Config {
    /// BENCHMARK, as given (its rule: [`super::layout::trackeval_rule`]).
    pub benchmark: String,
    /// TRACKERS_TO_EVAL (empty: every tracker folder).
    pub trackers: Vec<String>,
    /// SEQ_INFO: the sequences instead of the seqmap's.
    pub seq_info: Vec<String>,
    pub do_preproc: Option<bool>,
    /// Footing's own: the ground-truth rule instead of the benchmark's.
    pub mot_benchmark: Option<MotBenchmark>,
    pub metrics: Vec<String>,
    pub classes: Vec<String>,
    pub tracker_display_names: Vec<String>,
    pub threshold: Option<String>,
    pub input_as_zip: Option<bool>,
    pub output_summary: Option<bool>,
    pub output_detailed: Option<bool>,
    pub print_results: Option<bool>,
    pub print_only_combined: Option<bool>,
    pub output_empty_classes: Option<bool>,
}

/// TrackEval's evaluation and metric settings, checked as TrackEval checks them.
#[derive(Clone, Debug)]
pub struct Settings {
    /// Of HOTA, CLEAR, Identity and VACE the ones asked for, in TrackEval's order.
    pub metrics: Vec<&'static str>,
    pub trackers: Vec<String>,
    /// The sequences to evaluate; `None`: the seqmap's.
    pub sequences: Option<Vec<String>>,
    /// The ground truth's preprocessing rule.
    pub rule: MotBenchmark,
    pub display_names: Vec<String>,
    pub summary: bool,
    pub detailed: bool,
    /// Print the tables at all; only their COMBINED rows.
    pub print: bool,
    pub only_combined: bool,
    pub output_empty: bool,
    /// What TrackEval would warn about and go on (a metric name it does not know).
    pub warnings: Vec<String>,
}

impl Settings {
    pub fn check(c: &Config) -> Result<Settings, FolderError> {
        let refuse = |why: String| Err(FolderError::Setting(why));
        // `run_mot_challenge.py` picks its metric classes by name, in its own order; a name it
        // has no class for selects nothing.
        let mut warnings = Vec::new();
        let metrics: Vec<&'static str> = if c.metrics.is_empty() {
            trackeval_files::DEFAULT_METRICS.to_vec()
        } else {
            for m in c.metrics.iter().filter(|m| !trackeval_files::METRICS.contains(&m.as_str())) {
                warnings.push(format!("METRICS: {m:?} is none of HOTA, CLEAR, Identity, VACE (names as TrackEval spells them); TrackEval ignores it too"));
            }
            trackeval_files::METRICS.into_iter().filter(|m| c.metrics.iter().any(|x| x == m)).collect()
        };
        if metrics.is_empty() {
            return refuse("METRICS: no metrics selected for evaluation (HOTA, CLEAR, Identity, VACE)".into());
        }
        if let Some(class) = c.classes.iter().find(|c| !c.eq_ignore_ascii_case("pedestrian")) {
            return refuse(format!("CLASSES_TO_EVAL: {class:?}: only the pedestrian class is valid on MOTChallenge (as TrackEval)"));
        }
        if let Some(t) = &c.threshold {
            let ok = t.trim().parse::<f64>().is_ok_and(|x| x == 0.5);
            if !ok {
                return refuse(format!("THRESHOLD {t}: footing evaluates CLEAR and Identity at TrackEval's default, 0.5, only"));
            }
        }
        if c.input_as_zip == Some(true) {
            return refuse("INPUT_AS_ZIP True: zipped ground truth and results are not read; unzip them first".into());
        }
        if !c.tracker_display_names.is_empty() && c.tracker_display_names.len() != c.trackers.len() {
            return refuse(format!(
                "TRACKER_DISPLAY_NAMES: {} names for {} trackers to evaluate: List of tracker files and tracker display names do not match (TrackEval's words)",
                c.tracker_display_names.len(),
                c.trackers.len()
            ));
        }
        // DO_PREPROC False is no preprocessing, whatever the benchmark or `mot_benchmark` says.
        let do_preproc = c.do_preproc.unwrap_or(true);
        let rule = c.mot_benchmark.filter(|_| do_preproc).unwrap_or_else(|| super::layout::trackeval_rule(&c.benchmark, do_preproc));
        Ok(Settings {
            metrics,
            trackers: c.trackers.clone(),
            sequences: (!c.seq_info.is_empty()).then(|| c.seq_info.clone()),
            rule,
            display_names: c.tracker_display_names.clone(),
            summary: c.output_summary.unwrap_or(true),
            detailed: c.output_detailed.unwrap_or(true),
            print: c.print_results.unwrap_or(true),
            only_combined: c.print_only_combined.unwrap_or(false),
            output_empty: c.output_empty_classes.unwrap_or(true),
            warnings,
        })
    }
}

/// TrackEval's two result files (those `settings` asks for) in `out`, each written whole or
/// not at all.
fn write_trackeval_files(out: &Path, settings: &Settings, results: &[SequenceResult], combined: &SequenceResult) -> Result<(), FolderError> {
    std::fs::create_dir_all(out).map_err(io(out))?;
    let m = &settings.metrics;
    let files = [
        ("pedestrian_summary.txt", settings.summary.then(|| trackeval_files::summary_txt(combined, m))),
        ("pedestrian_detailed.csv", settings.detailed.then(|| trackeval_files::detailed_csv(results, combined, m))),
    ];
    for (file, text) in files {
        let Some(text) = text else { continue };
        let path = out.join(file);
        crate::project::write_atomic(&path, text.as_bytes()).map_err(io(&path))?;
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
