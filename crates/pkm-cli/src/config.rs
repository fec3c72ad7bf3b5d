//! Reading TOML study files: typed parsing (unknown fields are errors) and value checks, both
//! reporting the file, the dotted field path and the value.

use std::path::{Path, PathBuf};

use serde::de::DeserializeOwned;

use crate::error::{CliError, Result};

/// Largest study file read (bytes): study files are a few kB; a larger file is a wrong path
/// (a device such as `/dev/zero`, a data file), not read past this.
pub const MAX_FILE_BYTES: u64 = 1 << 20;

/// Reads and parses `file` into `T`; a parse error names the field and the value at the
/// error's position in the file.
pub fn load<T: DeserializeOwned>(file: &Path) -> Result<T> {
    let text = read_text(file)?;
    toml::from_str(&text).map_err(|e| parse_error(file, &text, &e))
}

/// The text of `file`, at most [`MAX_FILE_BYTES`] long.
fn read_text(file: &Path) -> Result<String> {
    use std::io::Read;
    let read_error = |source| CliError::Read {
        file: file.to_owned(),
        source,
    };
    let handle = std::fs::File::open(file).map_err(read_error)?;
    let mut text = String::new();
    handle
        .take(MAX_FILE_BYTES + 1)
        .read_to_string(&mut text)
        .map_err(read_error)?;
    if text.len() as u64 > MAX_FILE_BYTES {
        return Err(CliError::TooLarge {
            file: file.to_owned(),
            limit: MAX_FILE_BYTES,
        });
    }
    Ok(text)
}

/// Turns a `toml` error into a [`CliError`] naming the key found at the error's span.
fn parse_error(file: &Path, text: &str, e: &toml::de::Error) -> CliError {
    let message = e.message().trim().to_owned();
    let start = e.span().map_or(0, |s| s.start.min(text.len()));
    let line = text[..start].matches('\n').count() + 1;
    let line_start = text[..start].rfind('\n').map_or(0, |i| i + 1);
    let line_end = text[start..].find('\n').map_or(text.len(), |i| start + i);
    let line_text = &text[line_start..line_end];
    let table = if line_text.trim_start().starts_with('[') {
        table_header(line_text)
    } else {
        table_header(&text[..line_start])
    };
    let missing = backticked(&message, "missing field `");
    let (key, value) = match (line_text.split_once('='), missing) {
        (_, Some(field)) => (Some(field), "(missing)".to_owned()),
        (Some((k, v)), None) if !k.trim_start().starts_with('[') => (
            Some(k.trim().to_owned()),
            strip_comment(v).trim().to_owned(),
        ),
        _ => (None, String::new()),
    };
    match key {
        Some(key) => CliError::Field {
            file: file.to_owned(),
            field: join(&table, &key),
            value,
            reason: message,
        },
        None => CliError::Syntax {
            file: file.to_owned(),
            line,
            message,
        },
    }
}

/// `text` without a trailing `# comment` (a `#` inside a quoted string is kept).
fn strip_comment(text: &str) -> &str {
    let mut quote = None;
    for (i, ch) in text.char_indices() {
        match (quote, ch) {
            (None, '"' | '\'') => quote = Some(ch),
            (Some(q), c) if c == q => quote = None,
            (None, '#') => return &text[..i],
            _ => {}
        }
    }
    text
}

/// The text between `prefix` and the next backtick of `message`, if any.
fn backticked(message: &str, prefix: &str) -> Option<String> {
    let rest = &message[message.find(prefix)? + prefix.len()..];
    Some(rest[..rest.find('`')?].to_owned())
}

/// The last `[table]` or `[[array]]` header in `before`, without brackets.
fn table_header(before: &str) -> String {
    before
        .lines()
        .rev()
        .map(str::trim)
        .find(|l| l.starts_with('['))
        .map(|l| {
            let l = l.split('#').next().unwrap_or(l).trim();
            l.trim_matches(|c| c == '[' || c == ']').trim().to_owned()
        })
        .unwrap_or_default()
}

fn join(table: &str, key: &str) -> String {
    if table.is_empty() {
        key.to_owned()
    } else {
        format!("{table}.{key}")
    }
}

/// Checks values after parsing; every failure names `file`, the field and the value.
#[derive(Clone, Copy, Debug)]
pub struct Checker<'a> {
    file: &'a Path,
}

/// A finite number `> 0`, or the reason it is not.
pub fn positive(value: f64) -> std::result::Result<f64, &'static str> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err("must be a positive number")
    }
}

/// A finite number in `(0, 1]`, or the reason it is not.
pub fn fraction(value: f64) -> std::result::Result<f64, &'static str> {
    if value.is_finite() && value > 0.0 && value <= 1.0 {
        Ok(value)
    } else {
        Err("must be in (0, 1]")
    }
}

/// A number as the user would write it: plain for ordinary magnitudes, in exponent form
/// for very large or very small ones (`1e308`, not 309 digits).
fn number(value: f64) -> String {
    let magnitude = value.abs();
    if magnitude != 0.0 && magnitude.is_finite() && !(1e-4..1e6).contains(&magnitude) {
        format!("{value:e}")
    } else {
        value.to_string()
    }
}

impl<'a> Checker<'a> {
    /// A checker for the fields of `file`.
    #[must_use]
    pub fn new(file: &'a Path) -> Self {
        Self { file }
    }

    /// The error for `field` = `value`.
    pub fn error(&self, field: &str, value: impl ToString, reason: &str) -> CliError {
        CliError::Field {
            file: self.file.to_owned(),
            field: field.to_owned(),
            value: value.to_string(),
            reason: reason.to_owned(),
        }
    }

    /// A positive integer (`>= 1`).
    pub fn positive_int(&self, field: &str, value: i64) -> Result<usize> {
        usize::try_from(value)
            .ok()
            .filter(|&v| v >= 1)
            .ok_or_else(|| self.error(field, value, "must be a positive integer"))
    }

    /// A finite number `> 0`.
    pub fn positive(&self, field: &str, value: f64) -> Result<f64> {
        positive(value).map_err(|reason| self.error(field, number(value), reason))
    }

    /// A finite number `>= 0`.
    pub fn non_negative(&self, field: &str, value: f64) -> Result<f64> {
        if value.is_finite() && value >= 0.0 {
            Ok(value)
        } else {
            Err(self.error(field, number(value), "must be a non-negative number"))
        }
    }

    /// A finite number.
    pub fn finite(&self, field: &str, value: f64) -> Result<f64> {
        if value.is_finite() {
            Ok(value)
        } else {
            Err(self.error(field, number(value), "must be a finite number"))
        }
    }

    /// A number in `[min, max]` (a parameter's documented domain).
    pub fn within(&self, field: &str, value: f64, (min, max): (f64, f64)) -> Result<f64> {
        if (min..=max).contains(&value) {
            Ok(value)
        } else {
            // the ends in exponent form (`1e-9`), zero as `0`
            let end = |v: f64| {
                if v == 0.0 {
                    "0".to_owned()
                } else {
                    format!("{v:e}")
                }
            };
            Err(self.error(
                field,
                number(value),
                &format!("must be between {} and {}", end(min), end(max)),
            ))
        }
    }

    /// A finite number in `(0, 1]`.
    pub fn fraction(&self, field: &str, value: f64) -> Result<f64> {
        fraction(value).map_err(|reason| self.error(field, number(value), reason))
    }

    /// A non-empty list, each element checked by `check` (field `name[i]`).
    pub fn list<T: Copy, U>(
        &self,
        field: &str,
        values: &[T],
        check: impl Fn(&str, T) -> Result<U>,
    ) -> Result<Vec<U>> {
        if values.is_empty() {
            return Err(self.error(field, "[]", "must not be empty"));
        }
        values
            .iter()
            .enumerate()
            .map(|(i, &v)| check(&format!("{field}[{i}]"), v))
            .collect()
    }

    /// `path` read relative to the folder of the checked file.
    #[must_use]
    pub fn relative(&self, path: &str) -> PathBuf {
        self.file
            .parent()
            .map_or_else(|| PathBuf::from(path), |dir| dir.join(path))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[derive(Debug, serde::Deserialize)]
    #[serde(deny_unknown_fields)]
    #[allow(dead_code)] // the fields are only parsed
    struct Study {
        population: i64,
        names: Vec<String>,
    }

    #[derive(Debug, serde::Deserialize)]
    #[serde(deny_unknown_fields)]
    #[allow(dead_code)]
    struct File {
        study: Study,
    }

    fn error_of(text: &str) -> String {
        let e = toml::from_str::<File>(text).unwrap_err();
        parse_error(Path::new("x.toml"), text, &e).to_string()
    }

    #[test]
    fn parse_errors_name_the_field_and_the_value() {
        let e = error_of("[study]\npopulation = \"many#\" # comment\nnames = []\n");
        assert!(
            e.starts_with("x.toml: field `study.population` = \"many#\":"),
            "{e}"
        );
        let e = error_of("[study]\npopulaton = 3\nnames = []\n");
        assert!(e.contains("`study.populaton`") && e.contains("= 3"), "{e}");
        let e = error_of("[study]\nnames = []\n");
        assert!(e.contains("`study.population` = (missing)"), "{e}");
        let e = error_of("[study\n");
        assert!(e.starts_with("x.toml: line 1"), "{e}");
    }

    #[test]
    fn checks_name_the_field_and_the_value() {
        let c = Checker::new(Path::new("x.toml"));
        let e = c
            .positive_int("study.population", -3)
            .unwrap_err()
            .to_string();
        assert_eq!(
            e,
            "x.toml: field `study.population` = -3: must be a positive integer"
        );
        assert!(c.positive("a", 0.0).is_err() && c.positive("a", 2.0).is_ok());
        let e = c
            .list("r", &[0.1, -0.2], |f, v| c.positive(f, v))
            .unwrap_err()
            .to_string();
        assert!(e.contains("`r[1]` = -0.2"), "{e}");
        let e = c.within("eta", 1e308, (1e-3, 1e4)).unwrap_err().to_string();
        assert!(
            e.contains("`eta` = 1e308: must be between 1e-3 and 1e4"),
            "{e}"
        );
        assert_eq!(c.within("eta", 2.0, (1e-3, 1e4)).ok(), Some(2.0));
        assert!(c.within("eta", f64::NAN, (1e-3, 1e4)).is_err());
    }
}
