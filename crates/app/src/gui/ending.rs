//! Ending the app on SIGTERM or SIGINT (a logout, `kill`, Ctrl+C in its terminal) as closing the
//! window does, without the question: a watcher thread turns the signal into a flag and wakes the
//! UI; the frame loop then pushes `UiCommand::EndSession`, whose handler puts unsaved work in the
//! autosave, lets the project's lock go and closes the window.

use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};

/// Set once an end was asked for (by a signal, or a test).
pub type EndFlag = Arc<AtomicBool>;

/// Whether `flag` asks the app to end.
pub fn requested(flag: &EndFlag) -> bool {
    flag.load(Ordering::Relaxed)
}

/// Watch for SIGTERM and SIGINT from now on: the first sets `flag` and wakes `ctx`'s UI.
#[cfg(unix)]
pub fn watch(flag: EndFlag, ctx: egui::Context) -> std::io::Result<()> {
    use signal_hook::consts::{SIGINT, SIGTERM};
    let mut signals = signal_hook::iterator::Signals::new([SIGTERM, SIGINT])?;
    std::thread::Builder::new().name("signals".into()).spawn(move || {
        if signals.forever().next().is_some() {
            flag.store(true, Ordering::Relaxed);
            ctx.request_repaint();
        }
    })?;
    Ok(())
}

#[cfg(not(unix))]
pub fn watch(_flag: EndFlag, _ctx: egui::Context) -> std::io::Result<()> {
    Ok(())
}
