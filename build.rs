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
                    "cargo::warning=FFmpeg's development libraries not found ({name}): video decodes through the ffmpeg program only (far seeks are slower). apt install libavformat-dev libavcodec-dev libavutil-dev libswscale-dev pkg-config, then rebuild."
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
    build.compile("footing_libav");
    // Headers only: the libraries themselves are loaded at run time by their sonames (see the
    // shim's opening comment: linked, they cost every process ~40 ms before main).
    println!("cargo::rustc-link-lib=dl");
    println!("cargo::rustc-cfg=libav");
}
