//! An interactive explorer of a Pareto set: one self-contained HTML file (script and data
//! inline, no network request) with a scatter of any two columns chosen from menus, parallel
//! coordinates of the objectives with brushing to filter (drag along an axis; a click on it
//! clears its brush), and a detail panel with the selected row's variables, objectives,
//! constraint margins and drawing.
//!
//! The script (`src/explorer.js`, about 250 lines, written for this crate, no dependency)
//! reads the data from a `<script id="explorer-data" type="application/json">` element:
//! `{"title", "columns": [{"name", "unit", "kind"}], "rows": [{"label", "values", "drawing"}]}`,
//! a missing value being `null` and `drawing` whether row `i` has a drawing, which the page
//! holds as the SVG markup of a `<template id="drawing-i">` (inert until shown; not a JSON
//! string, which would escape every quote of it). The detail panel (`#detail`) shows each value with six
//! significant digits in a `<td class="value" data-column="NAME">`; each scatter point is a
//! `<circle class="point" data-row="K">`.
//!
//! # Example
//! ```
//! use pkm_report::explorer::{ColumnKind, Explorer};
//!
//! let html = Explorer::new("3-PRR Pareto set")
//!     .column("R", "m", ColumnKind::Variable)
//!     .column("m_t", "kg", ColumnKind::Objective)
//!     .column("R_w", "m", ColumnKind::Objective)
//!     .column("g1", "", ColumnKind::Constraint)
//!     .row("design 1", &[1.4, 44.5, 0.11, -0.2], None)
//!     .row("design 2", &[3.1, 484.8, 1.2, f64::NAN], Some("<svg></svg>".into()))
//!     .to_html();
//! assert!(html.contains("id=\"explorer-data\"") && !html.contains("http://cdn"));
//! assert!(html.contains("\"values\":[3.1,484.8,1.2,null]"));
//! ```

use std::fmt::Write;

/// The script of the explorer page.
const SCRIPT: &str = include_str!("explorer.js");

/// What a column holds.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ColumnKind {
    /// A design or placement variable.
    Variable,
    /// An objective (the parallel coordinates show these).
    Objective,
    /// A constraint value (`g <= 0` is met).
    Constraint,
}

impl ColumnKind {
    fn name(self) -> &'static str {
        match self {
            Self::Variable => "variable",
            Self::Objective => "objective",
            Self::Constraint => "constraint",
        }
    }
}

#[derive(Clone, Debug, PartialEq)]
struct Column {
    name: String,
    unit: String,
    kind: ColumnKind,
}

#[derive(Clone, Debug, PartialEq)]
struct Row {
    label: String,
    values: Vec<f64>,
    drawing: Option<String>,
}

/// A builder of the explorer page: columns, then rows (one value per column, in order; a
/// missing or non-finite value is shown as `-`) each with an optional inline SVG drawing.
#[derive(Clone, Debug, PartialEq)]
pub struct Explorer {
    title: String,
    columns: Vec<Column>,
    rows: Vec<Row>,
}

/// `s` as a JSON string literal.
fn json_string(s: &str) -> String {
    let mut out = String::with_capacity(s.len() + 2);
    out.push('"');
    for c in s.chars() {
        match c {
            '"' => out.push_str("\\\""),
            '\\' => out.push_str("\\\\"),
            '\n' => out.push_str("\\n"),
            '\r' => out.push_str("\\r"),
            '\t' => out.push_str("\\t"),
            // "</" would end the script element
            '/' => out.push_str("\\/"),
            c if (c as u32) < 0x20 => {
                let _ = write!(out, "\\u{:04x}", c as u32);
            }
            c => out.push(c),
        }
    }
    out.push('"');
    out
}

/// A JSON number, `null` when not finite (shortest form that reads back to the same `f64`).
fn json_number(v: f64) -> String {
    if v.is_finite() {
        format!("{v}")
    } else {
        "null".to_owned()
    }
}

fn escape_html(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

impl Explorer {
    /// An explorer titled `title`, without columns or rows.
    #[must_use]
    pub fn new(title: &str) -> Self {
        Self {
            title: title.to_owned(),
            columns: Vec::new(),
            rows: Vec::new(),
        }
    }

    /// Adds a column `name` of unit `unit` (empty for none).
    #[must_use]
    pub fn column(mut self, name: &str, unit: &str, kind: ColumnKind) -> Self {
        self.columns.push(Column {
            name: name.to_owned(),
            unit: unit.to_owned(),
            kind,
        });
        self
    }

    /// Adds a row `label` with `values` (one per column, in order; missing ones are shown as
    /// `-`, extra ones are dropped) and an optional SVG `drawing` for the detail panel.
    #[must_use]
    pub fn row(mut self, label: &str, values: &[f64], drawing: Option<String>) -> Self {
        let values = (0..self.columns.len())
            .map(|j| values.get(j).copied().unwrap_or(f64::NAN))
            .collect();
        // inline in HTML: the XML declaration of a standalone SVG file is not needed
        let drawing = drawing.map(|d| match d.find("<svg") {
            Some(start) => d[start..].to_owned(),
            None => d,
        });
        self.rows.push(Row {
            label: label.to_owned(),
            values,
            drawing,
        });
        self
    }

    /// The data as JSON (the content of the page's data element).
    #[must_use]
    pub fn to_json(&self) -> String {
        let mut out = format!("{{\"title\":{},\"columns\":[", json_string(&self.title));
        for (j, c) in self.columns.iter().enumerate() {
            let _ = write!(
                out,
                "{}{{\"name\":{},\"unit\":{},\"kind\":\"{}\"}}",
                if j > 0 { "," } else { "" },
                json_string(&c.name),
                json_string(&c.unit),
                c.kind.name()
            );
        }
        out.push_str("],\"rows\":[");
        for (i, r) in self.rows.iter().enumerate() {
            let values: Vec<String> = r.values.iter().map(|&v| json_number(v)).collect();
            let _ = write!(
                out,
                "{}\n{{\"label\":{},\"values\":[{}],\"drawing\":{}}}",
                if i > 0 { "," } else { "" },
                json_string(&r.label),
                values.join(","),
                if r.drawing.is_some() { "true" } else { "false" }
            );
        }
        out.push_str("]}");
        out
    }

    /// The self-contained HTML page.
    #[must_use]
    pub fn to_html(&self) -> String {
        let title = escape_html(&self.title);
        format!(
            "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>{title}</title>\n<style>\n\
             body {{ font-family: sans-serif; margin: 16px; }}\n\
             #top {{ display: flex; gap: 16px; flex-wrap: wrap; }}\n\
             #detail {{ min-width: 320px; max-width: 560px; }}\n\
             #detail table {{ border-collapse: collapse; }}\n\
             #detail th, #detail td {{ border-bottom: 1px solid #ddd; padding: 2px 8px; text-align: left; }}\n\
             #drawing svg {{ max-width: 540px; height: auto; }}\n\
             circle.point {{ cursor: pointer; }}\n\
             </style>\n</head>\n<body>\n<h1>{title}</h1>\n\
             <p>Click a point (or a line) to see its design; drag along an axis of the parallel \
             coordinates to keep only the rows inside the range (a click on the axis clears it). \
             <span id=\"count\"></span></p>\n\
             <div id=\"menus\"></div>\n\
             <div id=\"top\"><div id=\"scatter-box\"></div><div id=\"detail\"><p>No design selected.</p></div></div>\n\
             <div id=\"parallel-box\"></div>\n\
             <script id=\"explorer-data\" type=\"application/json\">{}</script>\n\
             {}<script>\n{SCRIPT}</script>\n</body>\n</html>\n",
            self.to_json(),
            self.templates()
        )
    }

    /// Each row's drawing as the markup of a `<template id="drawing-i">` element: inert until
    /// the detail panel clones it, and written as it is, where a JSON string would escape
    /// every quote of the SVG (a quarter of the page for the Orthoglide's four views).
    fn templates(&self) -> String {
        let mut out = String::new();
        for (i, r) in self.rows.iter().enumerate() {
            if let Some(svg) = &r.drawing {
                let _ = writeln!(out, "<template id=\"drawing-{i}\">{svg}</template>");
            }
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn json_escapes_strings_and_writes_missing_values_as_null() {
        let e = Explorer::new("a \"b\" </script>")
            .column("x", "m", ColumnKind::Variable)
            .column("f", "", ColumnKind::Objective)
            .row("one", &[1.5, f64::INFINITY], Some("<svg>\n</svg>".into()))
            .row("two", &[0.1], None);
        let json = e.to_json();
        assert!(json.contains(r#""title":"a \"b\" <\/script>""#), "{json}");
        assert!(json.contains(r#""values":[1.5,null]"#));
        assert!(json.contains(r#""values":[0.1,null]"#));
        assert!(json.contains(r#""drawing":true"#) && json.contains(r#""drawing":false"#));
        let html = e.to_html();
        // the drawing is written once, as a template of its row, not inside the JSON data
        assert!(html.contains("<template id=\"drawing-0\"><svg>\n</svg></template>"));
        assert!(!html.contains("drawing-1"));
        // one closing script tag per script element: the data cannot close its own early
        assert_eq!(html.matches("</script>").count(), 2);
        assert!(!html.contains("src=") && !html.contains("href="));
    }

    #[test]
    fn values_read_back_exactly() {
        let v = 0.1 + 0.2;
        assert_eq!(json_number(v).parse::<f64>().ok(), Some(v));
    }
}
