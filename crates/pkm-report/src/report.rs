//! A study report: one Markdown section and the data and figure files it links to.
//!
//! Studies (the 3-PRR synthesis, the motor selection, the path placement) return a
//! [`Report`]; the `pkm` command gathers them into one folder. Writing goes through a
//! temporary folder renamed at the end ([`Report::write_atomically`]), so a failed run leaves
//! nothing partial behind.

use std::fmt::Write;
use std::path::{Component, Path};

use crate::error::{ReportError, Result};

/// One file of a report: a relative name (e.g. `fig_2_8.svg`) and its text.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ReportFile {
    /// Relative file name inside the report folder (no `..`, not absolute).
    pub name: String,
    /// File contents (SVG, CSV, JSON or Markdown text).
    pub contents: String,
}

/// A report: Markdown text plus the files it links to.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Report {
    /// Markdown text (links to the files by their relative names).
    pub markdown: String,
    /// Data and figure files.
    pub files: Vec<ReportFile>,
}

impl Report {
    /// An empty report.
    #[must_use]
    pub fn new() -> Self {
        Self::default()
    }

    /// Adds a file; fails on a name that is empty, absolute, climbs with `..` or is already used.
    pub fn add_file(&mut self, name: impl Into<String>, contents: impl Into<String>) -> Result<()> {
        let name = name.into();
        let path = Path::new(&name);
        let relative =
            !name.is_empty() && path.components().all(|c| matches!(c, Component::Normal(_)));
        if !relative {
            return Err(ReportError::FileName { name });
        }
        if self.files.iter().any(|f| f.name == name) {
            return Err(ReportError::DuplicateFile { name });
        }
        self.files.push(ReportFile {
            name,
            contents: contents.into(),
        });
        Ok(())
    }

    /// Appends another report: its Markdown after ours, its files beside ours.
    pub fn append(&mut self, other: Report) -> Result<()> {
        self.markdown.push_str(&other.markdown);
        for f in other.files {
            self.add_file(f.name, f.contents)?;
        }
        Ok(())
    }

    /// Writes `markdown_name` (the Markdown text) and every file into `dir`, through a
    /// temporary sibling folder renamed at the end: on error nothing is left in `dir`'s place.
    /// `dir` must not exist yet or be an empty folder.
    pub fn write_atomically(&self, dir: &Path, markdown_name: &str) -> Result<()> {
        let io = |path: &Path, source: std::io::Error| ReportError::Io {
            path: path.display().to_string(),
            source,
        };
        if dir.exists() {
            let mut entries = std::fs::read_dir(dir).map_err(|e| io(dir, e))?;
            if entries.next().is_some() {
                return Err(ReportError::NotEmpty {
                    path: dir.display().to_string(),
                });
            }
        }
        let parent = match dir.parent() {
            Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
            _ => std::path::PathBuf::from("."),
        };
        std::fs::create_dir_all(&parent).map_err(|e| io(&parent, e))?;
        let stem = dir
            .file_name()
            .map_or_else(|| "report".to_owned(), |n| n.to_string_lossy().into_owned());
        let tmp = parent.join(format!(".{stem}.partial-{}", std::process::id()));
        let result = (|| {
            std::fs::create_dir_all(&tmp).map_err(|e| io(&tmp, e))?;
            let md = tmp.join(markdown_name);
            std::fs::write(&md, &self.markdown).map_err(|e| io(&md, e))?;
            for f in &self.files {
                let path = tmp.join(&f.name);
                if let Some(p) = path.parent() {
                    std::fs::create_dir_all(p).map_err(|e| io(p, e))?;
                }
                std::fs::write(&path, &f.contents).map_err(|e| io(&path, e))?;
            }
            if dir.exists() {
                std::fs::remove_dir(dir).map_err(|e| io(dir, e))?;
            }
            std::fs::rename(&tmp, dir).map_err(|e| io(dir, e))
        })();
        if result.is_err() {
            let _ = std::fs::remove_dir_all(&tmp);
        }
        result
    }
}

/// A Markdown table with a header row; cells are written as given (`|` is escaped).
#[must_use]
pub fn markdown_table<S: AsRef<str>>(header: &[&str], rows: &[Vec<S>]) -> String {
    let cell = |s: &str| s.replace('|', "\\|");
    let mut out = String::new();
    let _ = writeln!(
        out,
        "| {} |",
        header
            .iter()
            .map(|h| cell(h))
            .collect::<Vec<_>>()
            .join(" | ")
    );
    let _ = writeln!(out, "|{}", "---|".repeat(header.len()));
    for row in rows {
        let cells: Vec<String> = row.iter().map(|c| cell(c.as_ref())).collect();
        let _ = writeln!(out, "| {} |", cells.join(" | "));
    }
    out
}

/// Relative difference `(ours - thesis) / |thesis|` in percent, formatted with a sign
/// (`"n/a"` when the thesis value is zero or a value is not finite).
#[must_use]
pub fn relative_difference(ours: f64, thesis: f64) -> String {
    let d = (ours - thesis) / thesis.abs();
    if thesis == 0.0 || !d.is_finite() {
        "n/a".to_owned()
    } else {
        format!("{:+.1} %", 100.0 * d)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn file_names_must_stay_inside_the_folder() {
        let mut r = Report::new();
        assert!(r.add_file("fig.svg", "<svg/>").is_ok());
        assert!(r.add_file("data/front.csv", "a,b").is_ok());
        for bad in ["", "../x.svg", "/tmp/x.svg", "a/../../b"] {
            assert!(
                matches!(r.add_file(bad, ""), Err(ReportError::FileName { .. })),
                "{bad}"
            );
        }
        assert!(matches!(
            r.add_file("fig.svg", ""),
            Err(ReportError::DuplicateFile { .. })
        ));
    }

    #[test]
    fn writes_everything_or_nothing() {
        let base = std::env::temp_dir().join(format!("pkm-report-test-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&base);
        let mut r = Report::new();
        r.markdown = "# Report\n".into();
        r.add_file("data/a.csv", "x\n1\n").unwrap();
        let dir = base.join("out");
        r.write_atomically(&dir, "report.md").unwrap();
        assert_eq!(
            std::fs::read_to_string(dir.join("report.md")).unwrap(),
            "# Report\n"
        );
        assert_eq!(
            std::fs::read_to_string(dir.join("data/a.csv")).unwrap(),
            "x\n1\n"
        );
        // a second write into the now non-empty folder is refused and changes nothing
        assert!(matches!(
            r.write_atomically(&dir, "report.md"),
            Err(ReportError::NotEmpty { .. })
        ));
        assert_eq!(std::fs::read_dir(&base).unwrap().count(), 1);
        std::fs::remove_dir_all(&base).unwrap();
    }

    #[test]
    fn tables_escape_pipes_and_count_columns() {
        let t = markdown_table(&["a", "b"], &[vec!["1", "x|y"]]);
        assert_eq!(t, "| a | b |\n|---|---|\n| 1 | x\\|y |\n");
        assert_eq!(relative_difference(1.1, 1.0), "+10.0 %");
        assert_eq!(relative_difference(1.0, 0.0), "n/a");
    }
}
