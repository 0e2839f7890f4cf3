//! Reading input files: the one error type of every input (parameters, scenarios and their
//! disturbances, sweep specs, recordings), [`InputError`], naming the file, the line, the field
//! and what is wrong and what is allowed; text read with an error naming its file; TOML parsed
//! into a type with the line and the dotted field path of the problem. A check builds its
//! error from the field ([`InputError::field`]); the loader locates it in the file's text
//! ([`InputError::located`]).

use std::fmt;
use std::path::{Path, PathBuf};

/// An input file's error (parameters, scenarios, sweep specs, recordings): where and what.
#[derive(Clone, Debug, PartialEq)]
pub struct InputError {
    /// The file, when the parameters came from one.
    pub file: Option<PathBuf>,
    /// 1-based line, when known.
    pub line: Option<usize>,
    /// The field's dotted path, e.g. `quadrotor.mass_kg`, when known.
    pub field: Option<String>,
    /// What is wrong and what is allowed.
    pub message: String,
}

impl fmt::Display for InputError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match (&self.file, self.line) {
            (Some(file), Some(line)) => write!(f, "{}:{}: ", file.display(), line)?,
            (Some(file), None) => write!(f, "{}: ", file.display())?,
            (None, Some(line)) => write!(f, "line {line}: ")?,
            (None, None) => {}
        }
        if let Some(field) = &self.field {
            write!(f, "field `{field}`: ")?;
        }
        f.write_str(&self.message)
    }
}

impl std::error::Error for InputError {}

/// A problem that is not one field's (a message only).
impl From<String> for InputError {
    fn from(message: String) -> InputError {
        InputError {
            file: None,
            line: None,
            field: None,
            message,
        }
    }
}

/// The message a user reads (the session's setters answer with one).
impl From<InputError> for String {
    fn from(e: InputError) -> String {
        e.to_string()
    }
}

impl InputError {
    /// A problem with a field (its dotted path, e.g. `arm.link1_length_m` or
    /// `waypoints[2].end_s`), before the file and the line are known.
    pub fn field(field: impl Into<String>, message: impl Into<String>) -> Self {
        Self {
            file: None,
            line: None,
            field: Some(field.into()),
            message: message.into(),
        }
    }

    /// The field's dotted path ("" when the problem is not a field's).
    pub fn field_path(&self) -> &str {
        self.field.as_deref().unwrap_or("")
    }

    /// The same problem of a section's field seen from the whole file: `prefix.field`.
    pub fn within(mut self, prefix: &str) -> Self {
        self.field = Some(match self.field.take() {
            Some(f) if f.starts_with('[') => format!("{prefix}{f}"),
            Some(f) => format!("{prefix}.{f}"),
            None => prefix.to_owned(),
        });
        self
    }

    /// Located in the file's `text` (the line of its field, found by scanning for the key) and
    /// labelled with `file`.
    pub fn located(mut self, text: &str, file: Option<&Path>) -> Self {
        if self.line.is_none() {
            self.line = self
                .field
                .as_deref()
                .and_then(|f| line_of_key_path(text, f));
        }
        if self.file.is_none() {
            self.file = file.map(Path::to_owned);
        }
        self
    }
}

/// Read a text file, with an error that names it.
pub fn read_text(path: &Path) -> Result<String, InputError> {
    std::fs::read_to_string(path).map_err(|err| InputError {
        file: Some(path.to_owned()),
        line: None,
        field: None,
        message: format!("cannot read the file: {err}"),
    })
}

/// Deserialize TOML into `T`, turning a syntax or type error into a [`InputError`] with the
/// line and the field it happened at.
pub fn parse_toml<T: serde::de::DeserializeOwned>(
    text: &str,
    file: Option<&Path>,
) -> Result<T, InputError> {
    toml::from_str::<T>(text).map_err(|err| {
        let line = err.span().map(|s| line_of_offset(text, s.start));
        let field = line.and_then(|l| key_path_at_line(text, l));
        InputError {
            file: file.map(Path::to_owned),
            line,
            field,
            message: err.message().trim().to_owned(),
        }
    })
}

/// 1-based line of a byte offset.
pub fn line_of_offset(text: &str, offset: usize) -> usize {
    text[..offset.min(text.len())].matches('\n').count() + 1
}

/// Split a TOML line into its table header (`[a.b]` -> `a.b`, `[[a]]` -> `a`) or its key.
enum LineKind {
    Header(String),
    Key(String),
    Other,
}

fn classify_line(line: &str) -> LineKind {
    let t = line.trim();
    if let Some(rest) = t.strip_prefix("[[") {
        if let Some(end) = rest.find("]]") {
            return LineKind::Header(rest[..end].trim().to_owned());
        }
    } else if let Some(rest) = t.strip_prefix('[') {
        if let Some(end) = rest.find(']') {
            return LineKind::Header(rest[..end].trim().to_owned());
        }
    } else if !t.starts_with('#')
        && let Some(eq) = t.find('=')
    {
        let key = t[..eq].trim().trim_matches('"').to_owned();
        if !key.is_empty() {
            return LineKind::Key(key);
        }
    }
    LineKind::Other
}

/// The dotted key path written at a 1-based line (header plus key), if the line holds a key
/// or a header.
pub fn key_path_at_line(text: &str, line: usize) -> Option<String> {
    let mut table = String::new();
    for (i, l) in text.lines().enumerate() {
        let kind = classify_line(l);
        if i + 1 == line {
            return match kind {
                LineKind::Header(h) => Some(h),
                LineKind::Key(k) if table.is_empty() => Some(k),
                LineKind::Key(k) => Some(format!("{table}.{k}")),
                LineKind::Other => {
                    // Inside a multi-line value: report the table.
                    (!table.is_empty()).then_some(table)
                }
            };
        }
        if let LineKind::Header(h) = kind {
            table = h;
        }
    }
    None
}

/// The 1-based line where a dotted field path (`a.b.c`, indices like `[2]` ignored) is written,
/// for files laid out as `[table]` headers and `key = value` lines. For array-of-table paths
/// (`waypoints[3].time_s`) the n-th `[[waypoints]]` table is searched.
pub fn line_of_key_path(text: &str, path: &str) -> Option<usize> {
    // Split into (table path, key), remembering an array-of-tables index if any.
    let mut parts: Vec<(String, Option<usize>)> = Vec::new();
    for seg in path.split('.') {
        let (name, idx) = match seg.find('[') {
            Some(b) => (
                seg[..b].to_owned(),
                seg[b + 1..].trim_end_matches(']').parse::<usize>().ok(),
            ),
            None => (seg.to_owned(), None),
        };
        parts.push((name, idx));
    }
    let (key, _) = parts.pop()?;
    let want_table: String = parts
        .iter()
        .map(|(n, _)| n.as_str())
        .collect::<Vec<_>>()
        .join(".");
    let want_index = parts.last().and_then(|(_, i)| *i);
    let full_path = if want_table.is_empty() {
        key.clone()
    } else {
        format!("{want_table}.{key}")
    };
    let mut table = String::new();
    let mut seen_of_table = 0usize;
    let mut header_line = None;
    let mut full_header_line = None;
    for (i, l) in text.lines().enumerate() {
        match classify_line(l) {
            LineKind::Header(h) => {
                if h == full_path && full_header_line.is_none() {
                    full_header_line = Some(i + 1);
                }
                if h == want_table {
                    seen_of_table += 1;
                }
                table = h;
                if table == want_table && want_index.is_none_or(|n| n + 1 == seen_of_table) {
                    header_line = Some(i + 1);
                }
            }
            LineKind::Key(k) => {
                let matches_index = want_index.is_none_or(|n| n + 1 == seen_of_table);
                if table == want_table && k == key && matches_index {
                    return Some(i + 1);
                }
            }
            LineKind::Other => {}
        }
    }
    full_header_line.or(header_line)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn key_paths_and_lines() {
        let text = "a = 1\n[quadrotor]\nmass_kg = 2\n\n[[w]]\nt = 1\n[[w]]\nt = 2\n";
        assert_eq!(
            key_path_at_line(text, 3).as_deref(),
            Some("quadrotor.mass_kg")
        );
        assert_eq!(key_path_at_line(text, 1).as_deref(), Some("a"));
        assert_eq!(line_of_key_path(text, "quadrotor.mass_kg"), Some(3));
        assert_eq!(line_of_key_path(text, "w[1].t"), Some(8));
        assert_eq!(line_of_key_path(text, "w[0].t"), Some(6));
        assert_eq!(
            line_of_key_path(text, "quadrotor.inertia_xx_kg_m2"),
            Some(2)
        );
    }
}
