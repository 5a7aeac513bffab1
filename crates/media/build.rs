//! Compiles the in-process video decoder's shim (`src/media/libav.c`) against FFmpeg's headers
//! when their development files are installed (it loads the libraries at run time); without
//! them Footing decodes through the `ffmpeg` program alone (slower far seeks, nothing else
//! lost), so a fresh machine still builds.
//!
//! `FOOTING_LIBAV=1` makes the libraries required (CI sets it, so a missing package fails the
//! build instead of quietly testing the other decoder); `FOOTING_LIBAV=0` leaves them out.

const LIBS: [(&str, &str); 4] = [("libavformat", "58"), ("libavcodec", "58"), ("libavutil", "56"), ("libswscale", "5")];

fn main() {
    println!("cargo::rustc-check-cfg=cfg(libav)");
    println!("cargo::rerun-if-changed=build.rs");
    println!("cargo::rerun-if-changed=src/media/libav.c");
    println!("cargo::rerun-if-env-changed=FOOTING_LIBAV");
    println!("cargo::rerun-if-env-changed=PKG_CONFIG_PATH");
    let wanted = std::env::var("FOOTING_LIBAV").unwrap_or_default();
    if wanted == "0" {
        return;
    }
    // The shim loads `libX.so.N` with dlopen: ELF systems (Linux, the BSDs), not macOS or Windows.
    let os = std::env::var("CARGO_CFG_TARGET_OS").unwrap_or_default();
    if std::env::var("CARGO_CFG_TARGET_FAMILY").as_deref() != Ok("unix") || matches!(os.as_str(), "macos" | "ios") {
        if wanted == "1" {
            panic!("FOOTING_LIBAV=1: the in-process decoder loads FFmpeg by ELF soname, not available on {os}");
        }
        return;
    }
    // Probe for the headers and versions only: nothing links against the libraries.
    let mut found = Vec::new();
    for (name, version) in LIBS {
        match pkg_config::Config::new().atleast_version(version).cargo_metadata(false).probe(name) {
            Ok(lib) => found.push(lib),
            Err(e) => {
                if wanted == "1" {
                    panic!(
                        "FOOTING_LIBAV=1 but {name} ≥ {version} was not found ({e}): apt install libavformat-dev libavcodec-dev libavutil-dev libswscale-dev pkg-config"
                    );
                }
                println!(
                    "cargo::warning=FFmpeg's development libraries not found ({name}): video decodes through the ffmpeg program only (far seeks are slower). apt install libavformat-dev libavcodec-dev libavutil-dev libswscale-dev pkg-config, then `touch build.rs` (or `cargo clean -p footing`) and build again."
                );
                return;
            }
        }
    }
    let mut build = cc::Build::new();
    build.file("src/media/libav.c").warnings(true).extra_warnings(true).flag_if_supported("-std=c11");
    for lib in &found {
        build.includes(&lib.include_paths);
    }
    // Where pkg-config found them (an FFmpeg under /opt, say): tried before the loader's path.
    if let Some(dir) = found.iter().find_map(|l| l.link_paths.first()).and_then(|d| d.to_str()) {
        let quoted = format!("\"{}\"", dir.replace('\\', "\\\\").replace('"', "\\\""));
        build.define("FT_LIBDIR", Some(quoted.as_str()));
    }
    build.compile("footing_libav");
    // Headers only: the libraries themselves are loaded at run time by their sonames (see the
    // shim's opening comment: linked, every process would pay their loading before main).
    println!("cargo::rustc-link-lib=dl");
    println!("cargo::rustc-cfg=libav");
}
