//! Finding and loading ONNX Runtime's shared library (`ort` with `load-dynamic`: nothing is
//! linked or downloaded at build time).
//!
//! Order: `$ORT_DYLIB_PATH`, the `onnxruntime` entry of Footing's config file, Footing's cache
//! (filled by `footing setup` from the PyPI wheel). Nothing in `ort` may be called before the
//! library is loaded: `ort` panics when it has to find the library by itself and cannot.

use std::path::{Path, PathBuf};
use std::sync::Mutex;

use ort::environment::Environment;

use super::DetectError;

/// The wheel `footing setup` takes the library from (any 1.x ≥ 1.22 works with `api-22`).
pub const ORT_WHEEL: &str = "onnxruntime==1.32.0";

/// Where `footing setup` puts the library.
pub fn cache_lib_dir() -> PathBuf {
    crate::paths::cache_dir().join("onnxruntime")
}

/// Footing's config file: `$FOOTING_CONFIG`, else `$XDG_CONFIG_HOME/footing/config.json`, else
/// `~/.config/footing/config.json`. Keys: `onnxruntime` (library path), `models` (model folder).
pub fn config_path() -> PathBuf {
    if let Some(p) = std::env::var_os("FOOTING_CONFIG") {
        return PathBuf::from(p);
    }
    let base = std::env::var_os("XDG_CONFIG_HOME")
        .map(PathBuf::from)
        .or_else(|| std::env::var_os("HOME").map(|h| PathBuf::from(h).join(".config")))
        .unwrap_or_else(std::env::temp_dir);
    base.join("footing").join("config.json")
}

/// A string entry of the config file, if the file exists and has it.
pub fn config_entry(key: &str) -> Option<PathBuf> {
    let text = std::fs::read_to_string(config_path()).ok()?;
    let value: serde_json::Value = serde_json::from_str(&text).ok()?;
    value.get(key)?.as_str().map(PathBuf::from)
}

/// The first `libonnxruntime.so*` (or `.dylib`/`.dll`) in `dir`, newest name last-sorted.
fn lib_in(dir: &Path) -> Option<PathBuf> {
    let mut found: Vec<PathBuf> = std::fs::read_dir(dir)
        .ok()?
        .flatten()
        .map(|e| e.path())
        .filter(|p| {
            let name = p.file_name().and_then(|n| n.to_str()).unwrap_or("");
            (name.starts_with("libonnxruntime.so") || name.starts_with("libonnxruntime.") && name.ends_with(".dylib") || name == "onnxruntime.dll")
                && !name.contains("providers")
        })
        .collect();
    found.sort();
    found.pop()
}

/// Where the library is, or every place that was looked at.
pub fn find_library() -> Result<PathBuf, DetectError> {
    let mut searched = Vec::new();
    if let Some(p) = std::env::var_os("ORT_DYLIB_PATH") {
        let p = PathBuf::from(p);
        if p.is_file() {
            return Ok(p);
        }
        searched.push(format!("ORT_DYLIB_PATH={}", p.display()));
    }
    if let Some(p) = config_entry("onnxruntime") {
        if p.is_file() {
            return Ok(p);
        }
        searched.push(format!("{} (onnxruntime = {})", config_path().display(), p.display()));
    }
    let dir = cache_lib_dir();
    if let Some(p) = lib_in(&dir) {
        return Ok(p);
    }
    searched.push(dir.display().to_string());
    Err(DetectError::RuntimeMissing { searched: searched.join(", ") })
}

/// The ONNX Runtime version of a library file ("1.32"), without committing to it.
pub fn probe(path: &Path) -> Option<String> {
    ort::util::probe(path).map(|minor| format!("1.{minor}"))
}

/// ONNX Runtime allows one environment per process; every session shares it.
static ENVIRONMENT: Mutex<Option<Environment>> = Mutex::new(None);

/// The process's ONNX Runtime environment, loading the library on first use.
pub fn environment() -> Result<Environment, DetectError> {
    let mut slot = ENVIRONMENT.lock().unwrap_or_else(|e| e.into_inner());
    if let Some(env) = slot.as_ref() {
        return Ok(env.clone());
    }
    let path = find_library()?;
    let path = path.canonicalize().unwrap_or(path);
    let builder = ort::init_from(&path).map_err(|e| DetectError::RuntimeLoad { path: path.clone(), cause: e.to_string() })?;
    let env = builder.with_name("footing").build().map_err(|e| DetectError::RuntimeLoad { path: path.clone(), cause: e.to_string() })?;
    *slot = Some(env.clone());
    Ok(env)
}

/// Fetch the library from the PyPI wheel into the cache; returns what was done.
pub fn ensure_runtime(force: bool) -> Result<String, crate::setup::SetupError> {
    // One download at a time: tests run in threads of one process, and the unpacked file's
    // temporary name carries only the process id.
    static ONE_AT_A_TIME: Mutex<()> = Mutex::new(());
    let _guard = ONE_AT_A_TIME.lock().unwrap_or_else(|e| e.into_inner());
    if !force && let Ok(p) = find_library() {
        let version = probe(&p).map_or_else(|| "unknown version".to_string(), |v| format!("version {v}"));
        return Ok(format!("onnxruntime: using {} ({version})", p.display()));
    }
    let dir = cache_lib_dir();
    std::fs::create_dir_all(&dir)?;
    let dest = dir.join("libonnxruntime.so.1.32.0");
    crate::setup::from_wheel(ORT_WHEEL, "onnxruntime/capi/libonnxruntime.so", &dest)?;
    let version = probe(&dest).ok_or_else(|| crate::setup::SetupError::NotLoadable { path: dest.clone() })?;
    Ok(format!("onnxruntime: installed {} (version {version}, from the PyPI package {ORT_WHEEL})", dest.display()))
}
