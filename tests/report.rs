//! `footing report` on the sample: every file is written, the tables carry the numbers
//! `footing grid --json` prints, the figures are real drawings, and the HTML page stands alone.

use std::path::PathBuf;
use std::process::Command;

use serde_json::Value;

fn footing(args: &[&str]) -> (i32, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_footing")).args(args).arg("--quiet").output().unwrap();
    (out.status.code().unwrap_or(-1), String::from_utf8_lossy(&out.stdout).into(), String::from_utf8_lossy(&out.stderr).into())
}

fn sample() -> String {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("sample_data/sample.footing.json").to_string_lossy().into_owned()
}

const CONFIGS: &str = "B-GT-BT-*,B-GT-BS-30";

#[test]
fn the_reports_tables_equal_the_grids_json_and_its_figures_are_drawn() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("report");
    let (code, stdout, err) = footing(&["report", &sample(), "-o", out.to_str().unwrap(), "--configs", CONFIGS]);
    assert_eq!(code, 0, "{stdout}{err}");
    for t in ["grid", "categories", "failures", "dataset", "events"] {
        for ext in ["csv", "md", "tex"] {
            assert!(out.join(format!("{t}.{ext}")).is_file(), "{t}.{ext}");
        }
    }
    let (code, json, err) = footing(&["grid", &sample(), "--json", "--configs", CONFIGS]);
    assert_eq!(code, 0, "{err}");
    let cells: Vec<Value> = serde_json::from_str(&json).unwrap();
    assert_eq!(cells.len(), 4, "the three B-GT-BT buffers and B-GT-BS-30");
    // grid.csv: configuration,target,HOTA,IDF1,MOTA,IDSW (percent, one decimal).
    let csv = std::fs::read_to_string(out.join("grid.csv")).unwrap();
    let rows: Vec<Vec<&str>> = csv.lines().skip(1).map(|l| l.split(',').collect()).collect();
    assert_eq!(rows.len(), cells.len());
    for (row, cell) in rows.iter().zip(&cells) {
        assert_eq!(row[0], cell["name"].as_str().unwrap());
        let summary = &cell["combined"]["summary"];
        for (i, k) in [(2, "HOTA"), (3, "IDF1"), (4, "MOTA")] {
            let want = 100.0 * summary[k].as_f64().unwrap();
            assert!((row[i].parse::<f64>().unwrap() - want).abs() <= 0.05 + 1e-9, "{} {k}: {} vs {want}", row[0], row[i]);
        }
        assert_eq!(row[5].parse::<f64>().unwrap(), summary["IDSW"].as_f64().unwrap(), "{} IDSW", row[0]);
    }
    // failures.csv: the last column is each configuration's IDSW, the one before the untagged ones.
    let failures = std::fs::read_to_string(out.join("failures.csv")).unwrap();
    for (line, cell) in failures.lines().skip(1).zip(&cells) {
        let cols: Vec<&str> = line.split(',').collect();
        assert_eq!(cols[cols.len() - 1].parse::<i64>().unwrap(), cell["failures"]["total"].as_i64().unwrap(), "{line}");
        assert_eq!(cols[cols.len() - 2].parse::<i64>().unwrap(), cell["failures"]["untagged"].as_i64().unwrap(), "{line}");
    }
    let latex = std::fs::read_to_string(out.join("grid.tex")).unwrap();
    assert!(latex.contains("\\toprule") && latex.contains("B-GT-BT-30 & body"), "{latex}");
    let (_, printed, _) = footing(&["grid", &sample(), "--latex", "--configs", CONFIGS]);
    assert_eq!(printed, latex, "footing grid --latex prints the report's table");
    for f in ["failures", "track_lengths", "occlusion_gaps"] {
        let svg = std::fs::read_to_string(out.join(format!("{f}.svg"))).unwrap();
        assert!(svg.starts_with("<svg") && svg.contains("<rect"), "{f}.svg");
        let png = image::open(out.join(format!("{f}.png"))).unwrap().to_rgb8();
        let coloured = png.pixels().filter(|p| p.0.iter().max().unwrap() - p.0.iter().min().unwrap() > 60).count();
        assert!(coloured > 2000, "{f}.png has bars ({coloured} coloured px)");
    }
    let html = std::fs::read_to_string(out.join("index.html")).unwrap();
    assert_eq!(html.matches("<svg").count(), 3, "the figures inline");
    assert!(
        !html.contains("http://") || html.matches("http://").count() == html.matches("xmlns=\"http://www.w3.org/2000/svg\"").count(),
        "nothing fetched from the network"
    );
    assert!(html.contains("<table>") && html.contains("B-GT-BS-30"));
}

#[test]
fn an_unknown_configuration_is_named_with_the_choices() {
    let dir = tempfile::tempdir().unwrap();
    let (code, _, err) = footing(&["report", &sample(), "-o", dir.path().join("r").to_str().unwrap(), "--configs", "B-XX-*"]);
    assert_eq!(code, 2);
    assert!(err.contains("B-XX-*") && err.contains("B-GT-BT-30"), "{err}");
}
