//! The report's `index.html`: one file that opens from disk with no network — the figures
//! inline as SVG, the tables as HTML, links to every CSV/Markdown/LaTeX/PNG beside it.

use super::charts::Figure;
use super::tables::{Table, html_escape};
use crate::model::Dataset;

const STYLE: &str = "body{font-family:system-ui,sans-serif;margin:2em auto;max-width:1000px;color:#222}\
table{border-collapse:collapse;margin:1em 0 2em;font-size:14px}\
caption{text-align:left;font-weight:600;padding-bottom:.4em}\
th,td{padding:3px 10px;border-bottom:1px solid #ddd}th{border-bottom:2px solid #444;text-align:left}\
td.num,th.num{text-align:right;font-variant-numeric:tabular-nums}tr.group td{border-top:2px solid #444}\
figure{margin:1em 0 2em}figure svg{max-width:100%;height:auto}.files{font-size:13px;color:#555}";

pub fn page(ds: &Dataset, tables: &[Table], figures: &[Figure]) -> String {
    let mut out = format!(
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>{0} - Footing report</title>\n<style>{STYLE}</style>\n</head>\n<body>\n<h1>{0}</h1>\n<p>{1} sequence(s), written by <code>footing report</code> {2}.</p>\n",
        html_escape(&ds.name),
        ds.sequences.len(),
        env!("CARGO_PKG_VERSION")
    );
    for f in figures {
        out += &format!(
            "<figure id=\"{}\">\n{}\n<figcaption class=\"files\">{} (<a href=\"{0}.svg\">SVG</a>, <a href=\"{0}.png\">PNG</a>)</figcaption>\n</figure>\n",
            f.name,
            f.svg,
            html_escape(&f.title)
        );
    }
    for t in tables {
        out += &t.to_html();
        out += &format!("<p class=\"files\"><a href=\"{0}.csv\">CSV</a> · <a href=\"{0}.md\">Markdown</a> · <a href=\"{0}.tex\">LaTeX</a></p>\n", t.name);
    }
    out += "</body>\n</html>\n";
    out
}
