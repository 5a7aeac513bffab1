//! The two files TrackEval's `run_mot_challenge.py` writes per tracker and class —
//! `pedestrian_summary.txt` and `pedestrian_detailed.csv` — byte for byte as it writes them
//! (`utils.write_summary_results` / `write_detailed_results`, the metrics' `summary_results` and
//! `detailed_results`), so that scripts reading them keep working when Footing replaces it.

use serde_json::Value;

use super::SequenceResult;

/// The metrics `run_mot_challenge.py` may be asked for (its METRICS), in the order it runs them;
/// Count always runs after them.
pub const METRICS: [&str; 4] = ["HOTA", "CLEAR", "Identity", "VACE"];

/// The metrics it runs when not told (`default_metrics_config`).
pub const DEFAULT_METRICS: [&str; 3] = ["HOTA", "CLEAR", "Identity"];

/// Whether `metric`'s fields are written when `metrics` were asked for.
pub fn shown(metric: &str, metrics: &[&str]) -> bool {
    metric == "Count" || metrics.contains(&metric)
}

/// Each metric's fields in TrackEval's order: (metric, scalar fields, per-alpha array fields).
/// The scalars are a metric's `float_fields + integer_fields`, the arrays its
/// `float_array_fields + integer_array_fields`; Count runs always (TrackEval's `Evaluator` adds it).
const DETAILED: [(&str, &[&str], &[&str]); 5] = [
    (
        "HOTA",
        &["HOTA(0)", "LocA(0)", "HOTALocA(0)"],
        &["HOTA", "DetA", "AssA", "DetRe", "DetPr", "AssRe", "AssPr", "LocA", "OWTA", "HOTA_TP", "HOTA_FN", "HOTA_FP"],
    ),
    (
        "CLEAR",
        &[
            "MOTA",
            "MOTP",
            "MODA",
            "CLR_Re",
            "CLR_Pr",
            "MTR",
            "PTR",
            "MLR",
            "sMOTA",
            "CLR_F1",
            "FP_per_frame",
            "MOTAL",
            "MOTP_sum",
            "CLR_TP",
            "CLR_FN",
            "CLR_FP",
            "IDSW",
            "MT",
            "PT",
            "ML",
            "Frag",
            "CLR_Frames",
        ],
        &[],
    ),
    ("Identity", &["IDF1", "IDR", "IDP", "IDTP", "IDFN", "IDFP"], &[]),
    ("VACE", &["STDA", "ATA", "FDA", "SFDA", "VACE_IDs", "VACE_GT_IDs", "num_non_empty_timesteps"], &[]),
    ("Count", &["Dets", "GT_Dets", "IDs", "GT_IDs"], &[]),
];

/// Each metric's `summary_fields`, in the order TrackEval runs the metrics (Count last): the
/// columns of the printed tables, and of `pedestrian_summary.txt` once [`DEFAULT_ORDER`] sorts them.
pub const SUMMARY_FIELDS: [(&str, &[&str]); 5] = [
    ("HOTA", &["HOTA", "DetA", "AssA", "DetRe", "DetPr", "AssRe", "AssPr", "LocA", "OWTA", "HOTA(0)", "LocA(0)", "HOTALocA(0)"]),
    ("CLEAR", &["MOTA", "MOTP", "MODA", "CLR_Re", "CLR_Pr", "MTR", "PTR", "MLR", "sMOTA", "CLR_TP", "CLR_FN", "CLR_FP", "IDSW", "MT", "PT", "ML", "Frag"]),
    ("Identity", &["IDF1", "IDR", "IDP", "IDTP", "IDFN", "IDFP"]),
    ("VACE", &["SFDA", "ATA"]),
    ("Count", &["Dets", "GT_Dets", "IDs", "GT_IDs"]),
];

/// `write_summary_results`' `default_order`: these fields first, in this order; any other (VACE's)
/// after them, in the order the metrics ran.
const DEFAULT_ORDER: [&str; 39] = [
    "HOTA",
    "DetA",
    "AssA",
    "DetRe",
    "DetPr",
    "AssRe",
    "AssPr",
    "LocA",
    "OWTA",
    "HOTA(0)",
    "LocA(0)",
    "HOTALocA(0)",
    "MOTA",
    "MOTP",
    "MODA",
    "CLR_Re",
    "CLR_Pr",
    "MTR",
    "PTR",
    "MLR",
    "CLR_TP",
    "CLR_FN",
    "CLR_FP",
    "IDSW",
    "MT",
    "PT",
    "ML",
    "Frag",
    "sMOTA",
    "IDF1",
    "IDR",
    "IDP",
    "IDTP",
    "IDFN",
    "IDFP",
    "Dets",
    "GT_Dets",
    "IDs",
    "GT_IDs",
];

/// The fields TrackEval's metrics print as integers (`integer_fields` of `clear.py`,
/// `identity.py`, `count.py`): by name, as TrackEval does — Frag is held as a float (19.0)
/// and must still print as 19, not as the 1900 a percentage would.
const INTEGER_FIELDS: [&str; 15] = ["CLR_TP", "CLR_FN", "CLR_FP", "IDSW", "MT", "PT", "ML", "Frag", "IDTP", "IDFN", "IDFP", "Dets", "GT_Dets", "IDs", "GT_IDs"];

/// One field as TrackEval's summaries show it (`_summary_row`: the printed tables and
/// `pedestrian_summary.txt`): floats as `{0:1.5g}` of 100 × the value (arrays: of their
/// `np.mean`), integers ([`INTEGER_FIELDS`]) as `{0:d}`.
pub fn summary_cell(value: &Value, field: &str) -> String {
    match value {
        Value::Array(xs) => g5(100.0 * np_mean(&floats(xs))),
        Value::Number(n) if INTEGER_FIELDS.contains(&field) => n.as_i64().unwrap_or_else(|| n.as_f64().unwrap_or(0.0) as i64).to_string(),
        Value::Number(n) => g5(100.0 * n.as_f64().unwrap_or(0.0)),
        _ => String::new(),
    }
}

/// `pedestrian_summary.txt`: the field names and the combined sequences' values
/// ([`summary_cell`]), space-separated (`csv.writer(delimiter=' ')`, lines ending in CR LF).
pub fn summary_txt(combined: &SequenceResult, metrics: &[&str]) -> String {
    let raw = combined.raw();
    let mut fields: Vec<(&str, &str)> =
        SUMMARY_FIELDS.iter().filter(|(m, _)| shown(m, metrics)).flat_map(|&(metric, fields)| fields.iter().map(move |&f| (metric, f))).collect();
    // A stable sort: fields outside `default_order` keep the metrics' order after it.
    fields.sort_by_key(|(_, f)| DEFAULT_ORDER.iter().position(|d| d == f).unwrap_or(DEFAULT_ORDER.len()));
    let names: Vec<&str> = fields.iter().map(|(_, f)| *f).collect();
    let values: Vec<String> = fields.iter().map(|&(metric, f)| summary_cell(&raw[metric][f], f)).collect();
    format!("{}\r\n{}\r\n", names.join(" "), values.join(" "))
}

/// `pedestrian_detailed.csv`: a header, each sequence in name order, then `COMBINED`; every field
/// as Python's `str` writes it (integers as integers, floats as `repr`), each alpha of an array
/// (`HOTA___5` … `HOTA___95`) and its `np.mean` (`HOTA___AUC`); lines ending in CR LF.
pub fn detailed_csv(results: &[SequenceResult], combined: &SequenceResult, metrics: &[&str]) -> String {
    let detailed = || DETAILED.into_iter().filter(|(m, _, _)| shown(m, metrics));
    let mut header = vec!["seq".to_string()];
    for (_, scalars, arrays) in detailed() {
        header.extend(scalars.iter().map(|s| s.to_string()));
        for a in arrays {
            // `int(100 * x)` of `np.arange(0.05, 0.99, 0.05)`, as TrackEval labels them.
            header.extend(super::ALPHAS.iter().map(|x| format!("{a}___{}", (100.0 * x) as i64)));
            header.push(format!("{a}___AUC"));
        }
    }
    let mut out = header.join(",") + "\r\n";
    let mut sorted: Vec<&SequenceResult> = results.iter().collect();
    sorted.sort_by(|a, b| a.name.cmp(&b.name));
    for (name, r) in sorted.iter().map(|r| (r.name.as_str(), *r)).chain(std::iter::once(("COMBINED", combined))) {
        let raw = r.raw();
        let mut row = vec![csv_field(name)];
        for (metric, scalars, arrays) in detailed() {
            row.extend(scalars.iter().map(|s| python_str(&raw[metric][*s])));
            for a in arrays {
                let xs = floats(raw[metric][*a].as_array().map_or(&[][..], Vec::as_slice));
                row.extend(xs.iter().map(|&x| python_float(x)));
                row.push(python_float(np_mean(&xs)));
            }
        }
        out.push_str(&row.join(","));
        out.push_str("\r\n");
    }
    out
}

fn floats(xs: &[Value]) -> Vec<f64> {
    xs.iter().map(|x| x.as_f64().unwrap_or(f64::NAN)).collect()
}

/// A field as Python's `csv` module quotes it (minimal quoting: a separator, quote or line break).
fn csv_field(s: &str) -> String {
    if s.contains([',', '"', '\n', '\r']) { format!("\"{}\"", s.replace('"', "\"\"")) } else { s.to_string() }
}

/// `str()` of a value as TrackEval holds it: integers as integers, floats as Python's `repr`.
fn python_str(v: &Value) -> String {
    match v {
        Value::Number(n) if n.is_f64() => python_float(n.as_f64().unwrap_or(f64::NAN)),
        Value::Number(n) => n.to_string(),
        other => other.to_string(),
    }
}

/// Python's `repr` of a float (numpy's `str` of a float64 is the same): the shortest digits that
/// read back, in fixed notation for 1e-4 ≤ |x| < 1e16 (with `.0` on whole numbers), else as
/// `d.ddde±XX`.
pub fn python_float(x: f64) -> String {
    if x.is_nan() {
        return "nan".into();
    }
    if x.is_infinite() {
        return if x > 0.0 { "inf".into() } else { "-inf".into() };
    }
    if x == 0.0 {
        return if x.is_sign_negative() { "-0.0".into() } else { "0.0".into() };
    }
    // Rust's `{:e}` gives the same shortest digits: `d.ddde<exp>`.
    let sci = format!("{x:e}");
    let (mantissa, exp) = sci.split_once('e').expect("`{:e}` has an exponent");
    let exp: i32 = exp.parse().expect("an integer exponent");
    let (sign, mantissa) = mantissa.strip_prefix('-').map_or(("", mantissa), |m| ("-", m));
    let digits: String = mantissa.chars().filter(char::is_ascii_digit).collect();
    if !(-4..16).contains(&exp) {
        let (first, rest) = digits.split_at(1);
        let rest = if rest.is_empty() { String::new() } else { format!(".{rest}") };
        return format!("{sign}{first}{rest}e{}{:02}", if exp < 0 { '-' } else { '+' }, exp.abs());
    }
    let point = exp + 1; // digits before the decimal point
    if point <= 0 {
        return format!("{sign}0.{}{digits}", "0".repeat((-point) as usize));
    }
    let point = point as usize;
    if digits.len() <= point {
        format!("{sign}{digits}{}.0", "0".repeat(point - digits.len()))
    } else {
        format!("{sign}{}.{}", &digits[..point], &digits[point..])
    }
}

pub use super::numpy::mean as np_mean;

/// Python's `'{:1.5g}'.format(x)`: 5 significant digits, trailing zeros dropped, exponent form
/// outside 1e-4 ≤ |x| < 1e5.
pub fn g5(x: f64) -> String {
    if x == 0.0 || !x.is_finite() {
        return if x.is_nan() {
            "nan".into()
        } else if x == 0.0 {
            "0".into()
        } else {
            format!("{x}")
        };
    }
    let exp = x.abs().log10().floor() as i32;
    let rounded: f64 = format!("{x:.4e}").parse().unwrap_or(x);
    let exp = if rounded.abs() >= 10f64.powi(exp + 1) { exp + 1 } else { exp };
    if !(-4..5).contains(&exp) {
        let s = format!("{x:.4e}");
        let (m, e) = s.split_once('e').unwrap_or((&s, "0"));
        let m = if m.contains('.') { m.trim_end_matches('0').trim_end_matches('.') } else { m };
        let e: i32 = e.parse().unwrap_or(0);
        return format!("{m}e{}{:02}", if e < 0 { '-' } else { '+' }, e.abs());
    }
    let decimals = (4 - exp).max(0) as usize;
    let s = format!("{x:.decimals$}");
    if s.contains('.') { s.trim_end_matches('0').trim_end_matches('.').to_string() } else { s }
}

#[cfg(test)]
mod tests {
    use super::python_float;

    /// Python's `repr` (checked in CPython 3.11: `repr(x)` of each).
    #[test]
    fn floats_print_as_python_repr_prints_them() {
        let cases = [
            (0.5, "0.5"),
            (19.0, "19.0"),
            (1118.0, "1118.0"),
            (0.0001, "0.0001"),
            (0.00001, "1e-05"),
            (1.5e-7, "1.5e-07"),
            (1e16, "1e+16"),
            (1234567890123456.0, "1234567890123456.0"),
            (-0.25, "-0.25"),
            (0.1 + 0.2, "0.30000000000000004"),
            (0.0, "0.0"),
            (123.456, "123.456"),
            (2.5e20, "2.5e+20"),
        ];
        for (x, want) in cases {
            assert_eq!(python_float(x), want, "{x}");
        }
    }
}
