//! A text file being read, and the places in it.
//!
//! In: a path as the user typed it (`-` for standard input) and the file's text.
//! Out: `path:line:column` locations for byte spans (from the TOML parser's spans), the
//! dotted key at a span (`givens.lights[2].spot.cutoff`), and [`Error`]s that carry them.
//!
//! Invariants: lines and columns are 1-based; columns count characters, not bytes; a
//! location costs a binary search over the line starts (computed once), so locating every
//! question of a 100,000-question file stays linear. A leading UTF-8 byte-order mark is
//! dropped on reading. Echoed input is cut by [`crate::error::excerpt`]; a parser's whole message
//! to `4 × ECHO_LIMIT` characters.

use crate::error::Error;
use std::io::Read;
use std::ops::Range;
use std::sync::OnceLock;

#[derive(Clone, Debug)]
pub struct Source {
    pub path: String,
    pub text: String,
    /// Byte offsets of the line starts, computed on first use.
    lines: OnceLock<Vec<usize>>,
}

/// The most characters of a user's input an error message repeats.
pub const ECHO_LIMIT: usize = 60;

/// `text`, or its first `limit` characters and how long it was.
pub fn cut_to(text: &str, limit: usize) -> String {
    let count = text.chars().count();
    if count <= limit {
        return text.to_string();
    }
    let head: String = text.chars().take(limit).collect();
    format!("{head}… ({count} characters)")
}

/// A message from a parser, on one line and cut to a readable length.
fn one_line(message: &str) -> String {
    cut_to(&message.trim().replace('\n', "; "), 4 * ECHO_LIMIT)
}

impl Source {
    pub fn new(path: impl Into<String>, text: impl Into<String>) -> Self {
        let text: String = text.into();
        let text = match text.strip_prefix('\u{feff}') {
            Some(rest) => rest.to_string(),
            None => text,
        };
        Source {
            path: path.into(),
            text,
            lines: OnceLock::new(),
        }
    }

    /// Reads a file (`-`: standard input, named `<stdin>`); an unreadable one is an
    /// [`Error::Io`].
    pub fn read(path: &str) -> Result<Self, Error> {
        if path == "-" {
            let mut text = String::new();
            return std::io::stdin()
                .read_to_string(&mut text)
                .map(|_| Source::new("<stdin>", text))
                .map_err(|e| Error::Io {
                    path: "<stdin>".into(),
                    message: e.to_string(),
                });
        }
        std::fs::read_to_string(path)
            .map(|text| Source::new(path, text))
            .map_err(|e| Error::Io {
                path: path.to_string(),
                message: e.to_string(),
            })
    }

    fn line_starts(&self) -> &[usize] {
        self.lines.get_or_init(|| {
            std::iter::once(0)
                .chain(self.text.match_indices('\n').map(|(i, _)| i + 1))
                .collect()
        })
    }

    /// `line:column` of a byte offset.
    pub fn line_column(&self, offset: usize) -> (usize, usize) {
        let offset = offset.min(self.text.len());
        let starts = self.line_starts();
        let line = starts.partition_point(|&s| s <= offset);
        let start = starts[line - 1];
        let before = self.text.get(start..offset).unwrap_or("");
        (line, before.chars().count() + 1)
    }

    /// `path:line:column` of the start of `span`.
    pub fn location(&self, span: &Range<usize>) -> String {
        let (line, column) = self.line_column(span.start);
        format!("{}:{line}:{column}", self.path)
    }

    /// `path:line` (CSV rows have lines, not spans).
    pub fn line(&self, line: usize) -> String {
        format!("{}:{line}", self.path)
    }

    /// An [`Error::Input`] at `span`, naming `field`.
    pub fn error(&self, span: &Range<usize>, field: &str, message: impl Into<String>) -> Error {
        Error::input(format!("{}: {field}", self.location(span)), message)
    }

    /// A TOML parse or type error at its span, naming the key there
    /// (`t.toml:4:9: givens.lights[1].I_p: expected a number, …`).
    pub fn toml_error(&self, error: &toml::de::Error) -> Error {
        let message = one_line(error.message());
        let Some(span) = error.span() else {
            return Error::input(self.path.clone(), message);
        };
        let location = self.location(&span);
        let key = key_at(&self.text, span.start);
        let (key, message) = explain(key, &message);
        match key {
            Some(key) => Error::input(format!("{location}: {key}"), message),
            None => Error::input(location, message),
        }
    }
}

/// Plain words for the deserializer's messages, and the missing field named as a key.
fn explain(key: Option<String>, message: &str) -> (Option<String>, String) {
    if let Some(field) = message
        .strip_prefix("missing field `")
        .and_then(|rest| rest.split('`').next())
    {
        let key = Some(key.map_or(field.to_string(), |k| format!("{k}.{field}")));
        return (key, "missing: this key is required".into());
    }
    let plain = if message.contains("untagged enum RawValue") {
        "expected a number, an expression string (\"sqrt(3)/2\") or an array of them".to_string()
    } else if message.contains("untagged enum RawNormalize") {
        "expected true, false, or the list of the vectors normalized ([\"N\", \"L\", \"V\", \"H\"])"
            .to_string()
    } else {
        message.to_string()
    };
    (key, plain)
}

/// The dotted key whose entry holds byte `offset` (1-based indices for arrays of tables),
/// from a second, span-keeping parse of the text; `None` when it does not parse.
pub fn key_at(text: &str, offset: usize) -> Option<String> {
    let document = toml_edit::ImDocument::parse(text).ok()?;
    let mut entries = Vec::new();
    walk(document.as_table(), "", &mut entries);
    let containing = entries
        .iter()
        .filter(|(span, _)| span.start <= offset && offset < span.end.max(span.start + 1))
        .max_by_key(|(span, _)| span.start);
    let before = || {
        entries
            .iter()
            .filter(|(span, _)| span.start <= offset)
            .max_by_key(|(span, _)| span.start)
    };
    containing.or_else(before).map(|(_, path)| path.clone())
}

fn join(path: &str, key: &str) -> String {
    if path.is_empty() {
        key.to_string()
    } else {
        format!("{path}.{key}")
    }
}

type Entries = Vec<(Range<usize>, String)>;

fn walk(table: &dyn toml_edit::TableLike, path: &str, out: &mut Entries) {
    for (key, item) in table.iter() {
        let path = join(path, key);
        let key_start = table
            .get_key_value(key)
            .and_then(|(k, _)| k.span())
            .map(|s| s.start);
        let span = item.span();
        if let (Some(start), Some(span)) = (key_start.or(span.as_ref().map(|s| s.start)), &span) {
            out.push((start..span.end, path.clone()));
        }
        match item {
            toml_edit::Item::Table(t) => walk(t, &path, out),
            toml_edit::Item::ArrayOfTables(array) => {
                for (i, t) in array.iter().enumerate() {
                    let path = format!("{path}[{}]", i + 1);
                    if let Some(span) = t.span() {
                        out.push((span, path.clone()));
                    }
                    walk(t, &path, out);
                }
            }
            toml_edit::Item::Value(toml_edit::Value::InlineTable(t)) => walk(t, &path, out),
            _ => {}
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn locations_are_one_based_lines_and_character_columns() {
        let s = Source::new("a.toml", "x = 1\nyé = \"√2\"\n");
        assert_eq!(s.location(&(0..1)), "a.toml:1:1");
        let offset = s.text.find('"').unwrap();
        assert_eq!(s.location(&(offset..offset + 1)), "a.toml:2:6");
        assert_eq!(s.line_column(s.text.len()), (3, 1));
    }

    #[test]
    fn a_byte_order_mark_is_dropped() {
        let s = Source::new("b.csv", "\u{feff}student,a\n");
        assert!(s.text.starts_with("student"));
    }

    #[test]
    fn the_key_at_an_offset_names_tables_arrays_and_inline_tables() {
        let text = "[givens]\nk_d = 1\n[[givens.lights]]\nI_p = 1\n[[givens.lights]]\n\
                    spot = { direction = \"0,1,0\", cutoff = 2 }\n";
        let at = |needle: &str| key_at(text, text.find(needle).unwrap());
        assert_eq!(at("1\n[[").as_deref(), Some("givens.k_d"));
        assert_eq!(at("cutoff").as_deref(), Some("givens.lights[2].spot.cutoff"));
        assert_eq!(at("I_p").as_deref(), Some("givens.lights[1].I_p"));
    }
}
