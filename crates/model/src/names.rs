//! Names are data, never paths. Sequence, task, benchmark and media names come from files
//! strangers wrote (`seqinfo.ini`, CVAT `<name>`, project files); wherever one becomes part of a
//! path it goes through [`component`], and every file an export writes goes through
//! [`OutputRoot`], which refuses to leave its folder (also through a symlink inside it).

use std::path::{Component, Path, PathBuf};

/// Windows device names: a file called `CON` (or `con.txt`) cannot be written there.
const RESERVED: [&str; 22] = [
    "CON", "PRN", "AUX", "NUL", "COM1", "COM2", "COM3", "COM4", "COM5", "COM6", "COM7", "COM8", "COM9", "LPT1", "LPT2", "LPT3", "LPT4", "LPT5", "LPT6", "LPT7",
    "LPT8", "LPT9",
];

/// Longest component in bytes (file systems allow 255; room is left for suffixes).
const MAX_BYTES: usize = 200;

/// `name` as one safe path component: separators (`/`, `\`), NUL and control characters and
/// the characters Windows refuses (`:*?"<>|`) become `_`; leading dots and trailing dots and
/// spaces go; `.`/`..`/empty become `_`; reserved Windows names get a `_` prefix; long names
/// are cut at a character boundary. The same name always gives the same component.
pub fn component(name: &str) -> String {
    let mut s: String = name.chars().map(|c| if c.is_control() || "/\\:*?\"<>|".contains(c) { '_' } else { c }).collect();
    let trimmed = s.trim_start_matches('.').trim_end_matches(['.', ' ']).trim_start();
    s = trimmed.to_string();
    if s.is_empty() {
        return "_".into();
    }
    let stem = s.split('.').next().unwrap_or("").trim_end();
    if RESERVED.iter().any(|r| r.eq_ignore_ascii_case(stem)) {
        s.insert(0, '_');
    }
    if s.len() > MAX_BYTES {
        let mut cut = MAX_BYTES;
        while !s.is_char_boundary(cut) {
            cut -= 1;
        }
        s.truncate(cut);
    }
    s
}

/// Components for a list of names, made unique (`name`, `name-2`, …) so that two sequences
/// never share a folder or file.
pub fn unique_components<'a>(names: impl IntoIterator<Item = &'a str>) -> Vec<String> {
    let mut out: Vec<String> = Vec::new();
    for n in names {
        let base = component(n);
        let mut c = base.clone();
        let mut k = 2;
        while out.iter().any(|o| o.eq_ignore_ascii_case(&c)) {
            c = format!("{base}-{k}");
            k += 1;
        }
        out.push(c);
    }
    out
}

/// A value for a one-line `key=value` file (seqinfo.ini, seqmaps): control characters (a
/// newline would start a new key) become spaces.
pub fn one_line(value: &str) -> String {
    value.chars().map(|c| if c.is_control() { ' ' } else { c }).collect()
}

/// The folder an export writes into. Every file is named by safe components below it, and its
/// folder is checked after creation: a symlink that leads out of the root is refused.
#[derive(Debug, Clone)]
pub struct OutputRoot {
    root: PathBuf,
    /// The root with symlinks resolved.
    real: PathBuf,
}

impl OutputRoot {
    /// Create `dir` (and its parents) if needed.
    pub fn create(dir: &Path) -> std::io::Result<OutputRoot> {
        std::fs::create_dir_all(dir)?;
        let real = std::fs::canonicalize(dir)?;
        Ok(OutputRoot { root: dir.to_path_buf(), real })
    }

    pub fn path(&self) -> &Path {
        &self.root
    }

    /// The path of a file `parts` (each already a [`component`]) below the root, its folders
    /// created; an error if a part is not a plain name or the folder resolves outside the root.
    pub fn file(&self, parts: &[&str]) -> std::io::Result<PathBuf> {
        let refuse = |p: &Path, why: &str| {
            std::io::Error::new(std::io::ErrorKind::PermissionDenied, format!("{} {why} (output folder {})", p.display(), self.root.display()))
        };
        let mut p = self.root.clone();
        for (i, part) in parts.iter().enumerate() {
            let mut c = Path::new(part).components();
            if !matches!((c.next(), c.next()), (Some(Component::Normal(_)), None)) {
                return Err(std::io::Error::new(std::io::ErrorKind::InvalidInput, format!("'{part}' is not a plain file name")));
            }
            p.push(part);
            // Folder by folder, before anything is created: a symlink in the tree could lead out.
            match std::fs::symlink_metadata(&p) {
                Ok(m) if m.file_type().is_symlink() => {
                    return Err(refuse(&p, "is a symlink: it could lead outside the output folder, so it is not written through"));
                }
                Ok(m) if i + 1 < parts.len() && !m.is_dir() => return Err(refuse(&p, "is not a folder")),
                Ok(_) => {}
                Err(_) if i + 1 < parts.len() => std::fs::create_dir(&p)?,
                Err(_) => {}
            }
        }
        let dir = p.parent().expect("below the root");
        if !std::fs::canonicalize(dir)?.starts_with(&self.real) {
            return Err(refuse(dir, "leads outside the output folder"));
        }
        Ok(p)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hostile_names_become_one_plain_component() {
        for (name, want) in [
            ("../../../x/PWNED", "_.._.._x_PWNED"),
            ("/etc/passwd", "_etc_passwd"),
            ("..", "_"),
            (".", "_"),
            ("", "_"),
            (".hidden", "hidden"),
            ("a\\..\\b", "a_.._b"),
            ("CON", "_CON"),
            ("nul.txt", "_nul.txt"),
            ("x\0y", "x_y"),
            ("name\nimDir=evil", "name_imDir=evil"),
            ("ends. ", "ends"),
            ("TUD-Campus", "TUD-Campus"),
            ("Straße 1", "Straße 1"),
        ] {
            let c = component(name);
            assert_eq!(c, want, "{name:?}");
            let mut parts = Path::new(&c).components();
            assert!(matches!((parts.next(), parts.next()), (Some(Component::Normal(_)), None)), "{name:?} → {c:?}");
        }
        assert_eq!(component(&"é".repeat(300)).len(), 200);
        assert_eq!(unique_components(["a/b", "a_b", "A_B"]), vec!["a_b", "a_b-2", "A_B-3"]);
        assert_eq!(one_line("a\nb\rc"), "a b c");
    }

    #[test]
    fn the_output_root_refuses_names_and_symlinks_that_leave_it() {
        let tmp = tempfile::tempdir().unwrap();
        let root = OutputRoot::create(&tmp.path().join("out")).unwrap();
        assert!(root.file(&["a", "b.txt"]).unwrap().starts_with(tmp.path().join("out")));
        assert!(root.file(&["..", "x.txt"]).is_err());
        assert!(root.file(&["a/b", "x.txt"]).is_err());
        #[cfg(unix)]
        {
            std::os::unix::fs::symlink(tmp.path(), tmp.path().join("out/link")).unwrap();
            let err = root.file(&["link", "x.txt"]).unwrap_err().to_string();
            assert!(err.contains("outside the output folder"), "{err}");
            assert_eq!(std::fs::read_dir(tmp.path()).unwrap().count(), 1, "nothing created through the link");
        }
    }
}
