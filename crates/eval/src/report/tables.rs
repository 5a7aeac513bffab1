//! A table once, written four ways: CSV (for scripts), Markdown (for READMEs), LaTeX with
//! `booktabs` (ready to `\input` in a paper) and HTML (the report page).

/// Cells are text as they should be printed; `numeric[c]` right-aligns column `c`.
#[derive(Clone, Debug, PartialEq)]
pub struct Table {
    /// File stem (`grid` → `grid.csv`, `grid.md`, `grid.tex`).
    pub name: &'static str,
    pub caption: String,
    pub header: Vec<String>,
    pub numeric: Vec<bool>,
    pub rows: Vec<Vec<String>>,
    /// Row indices after which a rule separates groups (e.g. body | face).
    pub rules_after: Vec<usize>,
}

fn csv_field(s: &str) -> String {
    if s.contains([',', '"', '\n']) { format!("\"{}\"", s.replace('"', "\"\"")) } else { s.to_string() }
}

/// LaTeX's special characters, escaped.
fn tex(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' | '%' | '$' | '#' | '_' | '{' | '}' => {
                out.push('\\');
                out.push(c);
            }
            '~' => out.push_str("\\textasciitilde{}"),
            '^' => out.push_str("\\textasciicircum{}"),
            '\\' => out.push_str("\\textbackslash{}"),
            _ => out.push(c),
        }
    }
    out
}

pub fn html_escape(s: &str) -> String {
    s.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;").replace('"', "&quot;")
}

impl Table {
    pub fn to_csv(&self) -> String {
        let line = |cells: &[String]| cells.iter().map(|c| csv_field(c)).collect::<Vec<_>>().join(",") + "\n";
        let mut out = line(&self.header);
        for r in &self.rows {
            out += &line(r);
        }
        out
    }

    pub fn to_markdown(&self) -> String {
        let esc = |s: &str| s.replace('|', "\\|");
        let mut out = format!("| {} |\n", self.header.iter().map(|h| esc(h)).collect::<Vec<_>>().join(" | "));
        out += &format!("|{}|\n", self.numeric.iter().map(|n| if *n { "---:" } else { ":---" }).collect::<Vec<_>>().join("|"));
        for r in &self.rows {
            out += &format!("| {} |\n", r.iter().map(|c| esc(c)).collect::<Vec<_>>().join(" | "));
        }
        out
    }

    /// A `table` float with `booktabs` rules; `\input` it (needs `\usepackage{booktabs}`).
    pub fn to_latex(&self) -> String {
        let cols: String = self.numeric.iter().map(|n| if *n { 'r' } else { 'l' }).collect();
        let row = |cells: &[String]| cells.iter().map(|c| tex(c)).collect::<Vec<_>>().join(" & ") + " \\\\\n";
        let mut out = format!(
            "% Written by footing report; needs \\usepackage{{booktabs}}.\n\\begin{{table}}[t]\n\\centering\n\\caption{{{}}}\n\\label{{tab:footing-{}}}\n\\begin{{tabular}}{{{cols}}}\n\\toprule\n",
            tex(&self.caption),
            self.name
        );
        out += &row(&self.header);
        out += "\\midrule\n";
        for (i, r) in self.rows.iter().enumerate() {
            out += &row(r);
            if self.rules_after.contains(&i) && i + 1 < self.rows.len() {
                out += "\\midrule\n";
            }
        }
        out += "\\bottomrule\n\\end{tabular}\n\\end{table}\n";
        out
    }

    pub fn to_html(&self) -> String {
        let cell = |tag: &str, c: &str, num: bool| format!("<{tag}{}>{}</{tag}>", if num { " class=\"num\"" } else { "" }, html_escape(c));
        let mut out = format!("<table>\n<caption>{}</caption>\n<thead><tr>", html_escape(&self.caption));
        for (i, h) in self.header.iter().enumerate() {
            out += &cell("th", h, self.numeric.get(i).copied().unwrap_or(false));
        }
        out += "</tr></thead>\n<tbody>\n";
        for (ri, r) in self.rows.iter().enumerate() {
            let class = if ri > 0 && self.rules_after.contains(&(ri - 1)) { " class=\"group\"" } else { "" };
            out += &format!("<tr{class}>");
            for (i, c) in r.iter().enumerate() {
                out += &cell("td", c, self.numeric.get(i).copied().unwrap_or(false));
            }
            out += "</tr>\n";
        }
        out += "</tbody>\n</table>\n";
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn t() -> Table {
        Table {
            name: "t",
            caption: "A & B".into(),
            header: vec!["config".into(), "HOTA".into()],
            numeric: vec![false, true],
            rows: vec![vec!["B-GT-BT_30".into(), "91.5".into()], vec!["x,y".into(), "1.0".into()]],
            rules_after: vec![0],
        }
    }

    #[test]
    fn each_format_escapes_what_it_must() {
        let t = t();
        assert_eq!(t.to_csv(), "config,HOTA\nB-GT-BT_30,91.5\n\"x,y\",1.0\n");
        assert!(t.to_markdown().contains("|:---|---:|"));
        let tex = t.to_latex();
        assert!(
            tex.contains("\\caption{A \\& B}") && tex.contains("B-GT-BT\\_30 & 91.5 \\\\") && tex.contains("\\toprule") && tex.contains("\\begin{tabular}{lr}")
        );
        assert_eq!(tex.matches("\\midrule").count(), 2, "after the header and after row 0");
        assert!(t.to_html().contains("<caption>A &amp; B</caption>"));
    }
}
