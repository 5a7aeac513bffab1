//! Handlers of the background jobs: starting them from the panels' settings, and landing what
//! they hand back when the frame loop polls them (pre-fill's detections through the edit layer).

use std::sync::atomic::Ordering;

use crate::jobs::Job;

use super::super::app::App;
use super::super::{anonymize_job, prefill_job};
use super::UiCommand;

impl App {
    pub(in crate::gui) fn start_prefill(&mut self, settings: &prefill_job::Settings) {
        if self.jobs.prefill.is_some() {
            return;
        }
        let seq = self.nav.seq;
        let Some(s) = self.doc.sequence(seq) else { return };
        let Some(media) = self.doc.media_path(s) else {
            self.results.prefill_report = Some("this sequence has no video or frames to detect in".into());
            return;
        };
        let range = match (settings.selection_only, self.nav.range) {
            (true, Some((a, b))) => (a.min(b), a.max(b)),
            _ => (0, s.frame_count.saturating_sub(1)),
        };
        let checkpoint = prefill_job::checkpoint_for(self.doc.path.as_deref(), &media);
        self.results.prefill_report = None;
        match prefill_job::start((s, seq), media.clone(), range, settings, checkpoint, self.waker()) {
            Ok(job) => {
                self.jobs.prefill = Some(job);
                self.status = "pre-fill running...".into();
            }
            Err(e) => self.status = format!("pre-fill: {e}"),
        }
        self.panels.prefill.settings = settings.clone();
    }

    /// Land finished detections through the edit layer, as one undo step.
    pub(in crate::gui) fn land_prefill(&mut self, fin: prefill_job::Finished) {
        let Some(seq) = self.doc.sequence(fin.landing.seq) else { return };
        let (cmds, sum) = crate::detect::prefill::land(seq, &fin.frames, &fin.landing);
        self.doc.history.begin_group("Pre-fill");
        for c in cmds {
            self.edit(c);
        }
        self.doc.history.end_group();
        // The detections are in the document (and its autosave): the checkpoint is spent.
        fin.landed();
        let secs = fin.stats.wall.as_secs_f64().max(1e-9);
        let report = format!(
            "pre-fill: {} frames ({:.1} fps){}: {} new persons ({} body+face), {} detector keyframes, {} proposals{}",
            fin.stats.frames,
            fin.stats.frames as f64 / secs,
            if fin.resumed > 0 { format!(", {} resumed from the checkpoint", fin.resumed) } else { String::new() },
            sum.new_persons,
            sum.paired,
            sum.keyframes,
            sum.proposals,
            if sum.kept_manual > 0 { format!("; {} detections left out where your boxes are", sum.kept_manual) } else { String::new() }
        );
        self.status = report.clone();
        self.results.prefill_report = Some(report);
    }

    pub(in crate::gui) fn start_anonymize(&mut self, settings: &anonymize_job::Settings) {
        if self.jobs.anonymize.is_some() {
            return;
        }
        self.results.anonymize = None;
        let stage = self.panels.anonymize.stage.clone();
        stage.store(0, Ordering::Relaxed);
        match anonymize_job::start(self.doc.dataset.clone(), self.doc.base_dir.clone(), settings, stage, self.waker()) {
            Ok(job) => {
                self.jobs.anonymize = Some(job);
                self.status = format!("anonymised export to {}...", settings.out.display());
            }
            Err(e) => self.status = format!("anonymised export: {e}"),
        }
        self.panels.anonymize.settings = settings.clone();
    }

    pub(in crate::gui) fn poll_anonymize(&mut self) {
        let Some(done) = self.jobs.anonymize.as_ref().and_then(Job::poll) else { return };
        self.jobs.anonymize = None;
        match done.and_then(|r| r) {
            Ok(out) => {
                let r = &out.report;
                let checked = r.sequences.iter().any(|s| s.leak_check.is_some());
                self.status = match (checked, r.leaks) {
                    (false, _) => format!("anonymised export in {} (no leak check)", out.out.display()),
                    (true, 0) => format!("anonymised export in {}: no leaks", out.out.display()),
                    (true, n) => format!("anonymised export in {}: {n} leaks, listed in the export window", out.out.display()),
                };
                self.results.anonymize = Some(Ok(out));
            }
            Err(e) => {
                self.status = format!("anonymised export: {}", e.lines().next().unwrap_or_default());
                self.results.anonymize = Some(Err(e));
            }
        }
    }

    pub(in crate::gui) fn poll_jobs(&mut self) {
        self.poll_anonymize();
        if let Some(done) = self.jobs.prefill.as_ref().and_then(Job::poll) {
            self.jobs.prefill = None;
            match done.and_then(|r| r) {
                Ok(fin) => self.land_prefill(fin),
                Err(e) => {
                    self.status = format!("pre-fill: {}", e.lines().next().unwrap_or_default());
                    self.results.prefill_report = Some(e);
                }
            }
        }
        if let Some(done) = self.jobs.preview.as_ref().and_then(Job::poll) {
            self.jobs.preview = None;
            match done {
                Ok(out) => {
                    let s = out.result.summary();
                    self.status = format!(
                        "{}: HOTA {:.1}  IDF1 {:.1}  MOTA {:.1}  IDSW {}",
                        out.name,
                        100.0 * s["HOTA"].as_f64().unwrap_or(0.0),
                        100.0 * s["IDF1"].as_f64().unwrap_or(0.0),
                        100.0 * s["MOTA"].as_f64().unwrap_or(0.0),
                        s["IDSW"]
                    );
                    self.results.preview = Some(out);
                }
                Err(e) => self.status = format!("tracker preview: {e}"),
            }
        }
        if let Some(done) = self.jobs.grid.as_ref().and_then(Job::poll) {
            self.jobs.grid = None;
            match done {
                Ok(out) => {
                    self.status = format!("experiment grid: {} configurations", out.results.len());
                    self.results.grid = Some(out);
                }
                Err(e) => self.status = format!("experiment grid: {e}"),
            }
        }
    }

    /// The tracker preview on the sequence on screen, with `settings` (they become the panel's).
    pub(in crate::gui) fn run_preview(&mut self, settings: super::super::preview::Settings) {
        let Some(s) = self.doc.sequence(self.nav.seq) else { return };
        let rev = self.doc.history.revision();
        match super::super::preview::start(s.clone(), self.doc.base_dir.clone(), &settings, rev, self.waker()) {
            Ok(job) => {
                self.jobs.preview = Some(job);
                self.status = format!("running {}...", settings.cell().name());
            }
            Err(e) => self.status = format!("tracker preview: {e}"),
        }
        self.panels.preview.settings = settings;
    }

    /// Every configuration of the experiment grid on the dataset.
    pub(in crate::gui) fn run_grid(&mut self) {
        let rev = self.doc.history.revision();
        match super::super::grid_job::start(self.doc.dataset.clone(), self.doc.base_dir.clone(), rev, self.waker()) {
            Ok(job) => {
                self.jobs.grid = Some(job);
                self.status = "running the experiment grid...".into();
            }
            Err(e) => self.status = format!("experiment grid: {e}"),
        }
    }

    /// Cancel a running job (a no-op when none runs).
    pub(in crate::gui) fn cancel(&mut self, which: &UiCommand) {
        match which {
            UiCommand::CancelAnonymize => self.jobs.anonymize.as_ref().map(Job::cancel),
            UiCommand::CancelPrefill => self.jobs.prefill.as_ref().map(Job::cancel),
            UiCommand::CancelProxy => self.frames.proxy_job.as_ref().map(Job::cancel),
            _ => None,
        };
    }
}
