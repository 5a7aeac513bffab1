use std::path::PathBuf;
use std::process::ExitCode;

#[derive(clap::Args, Debug)]
pub struct Args {
    /// A project file, or media (a video file or a folder of frames).
    pub project: PathBuf,
    #[arg(long)]
    pub json: bool,
}

pub fn run(a: Args) -> super::CliResult {
    if !a.project.to_string_lossy().ends_with(crate::project::EXTENSION) {
        return media_info(&a);
    }
    let ds = super::load_project(&a.project)?;
    let rows: Vec<serde_json::Value> = ds
        .sequences
        .iter()
        .map(|s| {
            let boxes_of = |t: crate::model::Target| s.persons.iter().filter_map(|p| p.track(t)).map(|t| t.present_frames()).sum::<u64>();
            serde_json::json!({
                "body_boxes": boxes_of(crate::model::Target::Body), "face_boxes": boxes_of(crate::model::Target::Face),
                "name": s.name, "frames": s.frame_count, "fps": s.fps, "width": s.width, "height": s.height,
                "category": s.meta.category, "persons": s.persons.len(), "boxes": s.box_count(),
                "keyframes": s.keyframe_count(), "tags": s.tags.len(),
            })
        })
        .collect();
    if a.json {
        println!("{}", serde_json::to_string_pretty(&rows)?);
        return Ok(ExitCode::SUCCESS);
    }
    println!("{:<24} {:>7} {:>9} {:>8} {:>9} {:>5}  category", "sequence", "frames", "size", "persons", "boxes", "tags");
    for s in &ds.sequences {
        println!(
            "{:<24} {:>7} {:>9} {:>8} {:>9} {:>5}  {}",
            s.name,
            s.frame_count,
            format!("{}x{}", s.width, s.height),
            s.persons.len(),
            s.box_count(),
            s.tags.len(),
            s.meta.category
        );
    }
    Ok(ExitCode::SUCCESS)
}

/// `footing info MEDIA`: frames, fps, size and codec of a video or image folder.
fn media_info(a: &Args) -> super::CliResult {
    let m = crate::open::probe(&a.project).map_err(anyhow::Error::msg)?;
    let proxy = (!a.project.is_dir()).then(|| crate::media::Proxy::find(&a.project, &Default::default(), m.fps)).flatten();
    let proxy_path = proxy.as_ref().map(|p| p.path().display().to_string());
    if a.json {
        let v = serde_json::json!({"path": a.project, "frames": m.frames, "fps": m.fps, "width": m.width, "height": m.height, "describe": m.describe, "proxy": proxy_path});
        println!("{}", serde_json::to_string_pretty(&v)?);
    } else {
        println!("{}", m.describe);
        match proxy_path {
            Some(p) => println!("proxy: {p}"),
            None if !a.project.is_dir() => println!("proxy: none yet (`footing proxy {}` builds it; the app does when the video opens)", a.project.display()),
            None => {}
        }
    }
    Ok(ExitCode::SUCCESS)
}
