//! A study report: one Markdown section and the data and figure files it links to.
//!
//! Studies (the 3-PRR synthesis, the motor selection, the path placement) return a
//! [`Report`]; the `pkm` command gathers them into one folder. Writing goes through a
//! temporary folder renamed at the end ([`Report::write_atomically`]), so a failed run leaves
//! nothing partial behind.

use std::fmt::Write;
use std::path::{Component, Path, PathBuf};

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

    /// Checks, before any work is done, that [`write_atomically`](Self::write_atomically)
    /// can write into `dir`: `dir` is an empty folder or does not exist, and the nearest
    /// existing folder above it is a folder, not a file. Removes the temporary folders that
    /// runs killed while writing into `dir` left beside it, and returns them (on systems
    /// without `/proc`, where it cannot tell whether their process still runs, it only
    /// returns them).
    ///
    /// # Errors
    /// [`ReportError::NotEmpty`], [`ReportError::NotAFolder`] (naming the file in the way),
    /// [`ReportError::Io`].
    pub fn check_destination(dir: &Path) -> Result<Vec<PathBuf>> {
        if dir.exists() {
            if !dir.is_dir() {
                return Err(ReportError::NotAFolder {
                    path: dir.display().to_string(),
                    target: dir.display().to_string(),
                });
            }
            let mut entries = std::fs::read_dir(dir).map_err(|e| io(dir, e))?;
            if entries.next().is_some() {
                return Err(ReportError::NotEmpty {
                    path: dir.display().to_string(),
                });
            }
        } else if let Some(file) = dir.ancestors().skip(1).find(|a| a.exists() && !a.is_dir()) {
            return Err(ReportError::NotAFolder {
                path: file.display().to_string(),
                target: dir.display().to_string(),
            });
        }
        stale_partials(dir)
    }

    /// Writes `markdown_name` (the Markdown text) and every file into `dir`, through a
    /// temporary sibling folder renamed at the end: on error nothing is left in `dir`'s place.
    /// `dir` must not exist yet or be an empty folder (see
    /// [`check_destination`](Self::check_destination), which this calls first).
    ///
    /// # Errors
    /// Those of [`check_destination`](Self::check_destination), and [`ReportError::Io`].
    pub fn write_atomically(&self, dir: &Path, markdown_name: &str) -> Result<()> {
        Self::check_destination(dir)?;
        let parent = parent_of(dir);
        std::fs::create_dir_all(&parent).map_err(|e| io(&parent, e))?;
        let tmp = parent.join(format!("{}{}", partial_prefix(dir), std::process::id()));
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

/// An I/O error on `path`.
fn io(path: &Path, source: std::io::Error) -> ReportError {
    ReportError::Io {
        path: path.display().to_string(),
        source,
    }
}

/// The folder that holds `dir` (`.` for a bare name).
fn parent_of(dir: &Path) -> PathBuf {
    match dir.parent() {
        Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
        _ => PathBuf::from("."),
    }
}

/// The name of the temporary folders beside `dir`, up to the process id:
/// `.NAME.partial-`.
fn partial_prefix(dir: &Path) -> String {
    let stem = dir
        .file_name()
        .map_or_else(|| "report".to_owned(), |n| n.to_string_lossy().into_owned());
    format!(".{stem}.partial-")
}

/// The temporary folders beside `dir` of processes that no longer run, removed where
/// `/proc` tells which processes run (kept and only listed elsewhere).
fn stale_partials(dir: &Path) -> Result<Vec<PathBuf>> {
    let parent = parent_of(dir);
    let prefix = partial_prefix(dir);
    let Ok(entries) = std::fs::read_dir(&parent) else {
        return Ok(Vec::new());
    };
    let proc = Path::new("/proc/self").exists();
    let mut stale = Vec::new();
    for entry in entries.flatten() {
        let name = entry.file_name().to_string_lossy().into_owned();
        let Some(pid) = name
            .strip_prefix(&prefix)
            .and_then(|p| p.parse::<u32>().ok())
        else {
            continue;
        };
        let path = entry.path();
        if pid == std::process::id() || !path.is_dir() {
            continue;
        }
        if proc {
            if Path::new("/proc").join(pid.to_string()).exists() {
                continue;
            }
            std::fs::remove_dir_all(&path).map_err(|e| io(&path, e))?;
        }
        stale.push(path);
    }
    Ok(stale)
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
    // the percentage, not only the ratio, must be finite (a ratio near f64::MAX overflows)
    let percent = 100.0 * ((ours - thesis) / thesis.abs());
    if thesis == 0.0 || !percent.is_finite() {
        "n/a".to_owned()
    } else {
        format!("{percent:+.1} %")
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
    fn a_file_in_the_way_is_named_before_any_work() {
        let base = std::env::temp_dir().join(format!("pkm-report-file-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&base);
        std::fs::create_dir_all(&base).unwrap();
        let file = base.join("plain");
        std::fs::write(&file, "x").unwrap();
        // the output folder is the file itself, or lies under it
        for dir in [file.clone(), file.join("out"), file.join("deeper/out")] {
            let err = Report::check_destination(&dir).unwrap_err();
            assert!(
                matches!(&err, ReportError::NotAFolder { path, .. } if path == &file.display().to_string()),
                "{err}"
            );
            assert!(err.to_string().contains("is a file, not a folder"), "{err}");
        }
        std::fs::remove_dir_all(&base).unwrap();
    }

    #[test]
    fn leftovers_of_dead_runs_are_removed_and_live_ones_kept() {
        let base = std::env::temp_dir().join(format!("pkm-report-stale-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&base);
        let dir = base.join("out");
        // a process id above the kernel's pid_max (4194304) never runs; ours does
        let dead = base.join(".out.partial-4294967295");
        let live = base.join(format!(".out.partial-{}", std::process::id()));
        let other = base.join(".other.partial-4294967295");
        for d in [&dead, &live, &other] {
            std::fs::create_dir_all(d.join("chapter2")).unwrap();
        }
        let removed = Report::check_destination(&dir).unwrap();
        assert_eq!(removed, vec![dead.clone()]);
        if Path::new("/proc/self").exists() {
            assert!(!dead.exists());
        }
        assert!(live.exists() && other.exists());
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
