//! Every file in tests/malformed/ must fail with a clear message naming the file, the place and
//! the cause (listed in expected.tsv), and never panic.

use std::path::Path;

use footing::formats;
use footing::model::Target;

fn error_of(path: &Path) -> String {
    let name = path.file_name().unwrap().to_string_lossy();
    let result = std::panic::catch_unwind(|| {
        // `import_*` files are what a user hands `footing import` by mistake (a project, JSON).
        if name.ends_with(".footing.json") && !name.starts_with("import_") {
            footing::project::load(path).map(|_| ()).map_err(|e| e.to_string())
        } else {
            formats::import(path, Target::Body).map(|_| ()).map_err(|e| e.to_string())
        }
    });
    match result {
        Ok(Err(message)) => message,
        Ok(Ok(())) => panic!("{name}: accepted, but it is malformed"),
        Err(_) => panic!("{name}: panicked"),
    }
}

#[test]
fn every_malformed_file_gets_its_expected_message() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/malformed");
    let expected = std::fs::read_to_string(dir.join("expected.tsv")).unwrap();
    let mut checked = 0;
    for line in expected.lines() {
        let (file, message) = line.split_once('\t').unwrap();
        let err = error_of(&dir.join(file));
        assert!(err.contains(file), "{file}: the message names the file: {err}");
        assert!(err.contains(message), "{file}: expected «{message}» in «{err}»");
        checked += 1;
    }
    let files = std::fs::read_dir(&dir).unwrap().count() - 1;
    assert_eq!(checked, files, "every file in the corpus has an expected message");
    assert!(checked >= 30);
}

#[test]
#[ignore]
fn print_all_messages() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/malformed");
    let expected = std::fs::read_to_string(dir.join("expected.tsv")).unwrap();
    for line in expected.lines() {
        let (file, _) = line.split_once('\t').unwrap();
        println!("{file}\t{}", error_of(&dir.join(file)).replace(&format!("{}/", dir.display()), ""));
    }
}
