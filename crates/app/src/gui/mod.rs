//! The desktop app (feature `gui`): eframe with the wgpu renderer over the GUI-free library.
//! `app` holds the state and runs the frame, `command` is the one place it changes, `panels`
//! draw through a narrow context, `canvas` and `timeline` are the two big views.

mod anonymize_job;
mod app;
pub mod bench;
pub mod canvas;
mod command;
pub mod compare_view;
mod derived;
mod dialogs;
mod document;
pub mod ending;
mod fix_menu;
mod frame_view;
pub mod grid_job;
pub mod keymap;
pub mod label_dialog;
mod nav;
mod open;
mod palette;
pub mod panels;
pub mod prefill_job;
pub mod preview;
pub mod project_dialogs;
mod state;
pub mod timeline;

pub use app::{AUTOSAVE_SECS, App};
pub use command::UiCommand;
pub use document::Document;
pub use nav::{Nav, Tool};
pub use open::{default_path, open};
pub use state::{Jobs, Results};

/// Why the app did not run (or its benchmark did not finish).
#[derive(Debug, thiserror::Error)]
pub enum AppError {
    /// What was given could not be opened (its reader's words).
    #[error("{0}")]
    Open(String),
    #[error("could not open a window: {0}")]
    Window(String),
    #[error(transparent)]
    Media(#[from] crate::media::MediaError),
    #[error("{0}")]
    Bench(String),
}

/// Open `path` (or the bundled sample) in a window; `proxies`: build intra-frame proxies of
/// videos in the background (`footing open --no-proxy` turns it off).
pub fn run(path: Option<std::path::PathBuf>, proxies: bool) -> Result<(), AppError> {
    let path = path.unwrap_or_else(default_path);
    let mut app = match open::open_with(&path, &crate::formats::LabelMap::default()) {
        Ok(doc) => App::new(doc),
        // A CVAT file whose labels need mapping: the window opens and asks.
        Err(open::OpenError::Labels(_)) => {
            let mut app = App::new(Document::new(crate::model::Dataset::default(), None, std::path::PathBuf::from(".")));
            app.push(UiCommand::Open(path.clone()));
            app
        }
        Err(e) => return Err(AppError::Open(e.to_string())),
    };
    if proxies {
        app.enable_proxies();
    }
    // A video needs ffmpeg; fetch the pinned one once rather than show blank frames.
    let wants_video = app.doc.dataset.sequences.iter().any(|s| matches!(s.media, crate::model::MediaRef::Video { .. }));
    if wants_video && crate::media::find_ffmpeg().is_none() {
        eprintln!("footing: no ffmpeg found; fetching one (once) with `footing setup`…");
        match crate::setup::ensure_ffmpeg(false) {
            Ok(msg) => {
                eprintln!("{msg}");
                app.load_media();
            }
            Err(e) => eprintln!("footing: {e:#}; frames stay blank until ffmpeg is installed"),
        }
    }
    let options = eframe::NativeOptions {
        viewport: egui::ViewportBuilder::default()
            .with_title("Footing")
            .with_app_id("footing")
            .with_inner_size([1400.0, 900.0])
            .with_min_inner_size([800.0, 500.0])
            .with_drag_and_drop(true),
        ..Default::default()
    };
    let end = app.end_flag();
    eframe::run_native(
        "footing",
        options,
        Box::new(move |cc| {
            if let Err(e) = ending::watch(end, cc.egui_ctx.clone()) {
                eprintln!("footing: SIGTERM will end the app without saving to the autosave: {e}");
            }
            Ok(Box::new(app))
        }),
    )
    .map_err(|e| AppError::Window(e.to_string()))
}
