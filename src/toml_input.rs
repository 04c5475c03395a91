//! Reading user TOML files with messages that name the file, the line and the field.
//!
//! In: a file's name and text.
//! Out: a [`Document`]: the parsed table, and typed getters (`number`, `vector`, `colour`,
//! `string`, `boolean`, `integer`) that accept numbers or expressions (`"sqrt(3)/2"`) and
//! fail with `file:line: field: what was expected`.
//!
//! Syntax errors come from the TOML parser (with its line and column). For the lines of
//! fields, the text is scanned once for `key =` lines under their `[table]` / `[[array]]`
//! headers, so `objects[2].material` maps to the line where that key is written.

use crate::error::{Error, excerpt};
use crate::expr::parse_number;
use std::collections::HashMap;
use toml::{Table, Value};

pub struct Document {
    pub name: String,
    pub table: Table,
    lines: HashMap<String, usize>,
}

/// A field's path inside the document, such as `objects[2].material`.
pub fn join(path: &str, key: &str) -> String {
    if path.is_empty() {
        key.to_string()
    } else {
        format!("{path}.{key}")
    }
}

impl Document {
    /// Parses `text` (a BOM and any line endings allowed, see [`crate::text::normalized`]);
    /// a syntax error is one line naming the file, line and column.
    pub fn parse(name: &str, text: &str) -> Result<Self, Error> {
        let text = crate::text::normalized(text);
        let table: Table = text.parse().map_err(|e: toml::de::Error| {
            let location = e.span().map_or(name.to_string(), |s| {
                let before = &text[..s.start.min(text.len())];
                let line = before.matches('\n').count() + 1;
                let column = before.rsplit('\n').next().map_or(0, |l| l.chars().count()) + 1;
                format!("{name}:{line}:{column}")
            });
            Error::input(location, one_line(e.message()))
        })?;
        Ok(Document {
            name: name.to_string(),
            table,
            lines: key_lines(&text),
        })
    }

    /// `file:line: path` for a field (the nearest enclosing path with a known line).
    pub fn location(&self, path: &str) -> String {
        let mut probe = path.to_string();
        loop {
            // a key may be as long as a line: quoted cut
            if let Some(line) = self.lines.get(&probe) {
                return format!("{}:{}: {}", self.name, line, excerpt(path));
            }
            match probe.rfind(['.', '[']) {
                Some(i) => probe.truncate(i),
                None => return format!("{}: {}", self.name, excerpt(path)),
            }
        }
    }

    /// An error at a field.
    pub fn error(&self, path: &str, message: impl Into<String>) -> Error {
        Error::input(self.location(path), message)
    }

    /// Re-locates an error from a validating constructor at the field that caused it.
    pub fn relocate(&self, path: &str, error: Error) -> Error {
        self.error(path, error.to_string())
    }

    pub fn get<'a>(&self, table: &'a Table, path: &str, key: &str) -> Result<&'a Value, Error> {
        table
            .get(key)
            .ok_or_else(|| self.error(&join(path, key), "missing"))
    }

    /// A number: a TOML integer or float, or a string holding an expression.
    pub fn number_value(&self, value: &Value, path: &str) -> Result<f64, Error> {
        match value {
            Value::Integer(i) => Ok(*i as f64),
            Value::Float(f) if f.is_finite() => Ok(*f),
            Value::Float(f) => Err(self.error(path, format!("{f} is not a finite number"))),
            Value::String(s) => parse_number(s, "").map_err(|e| self.error(path, strip_field(e))),
            other => Err(self.error(path, format!("expected a number, found {}", other.type_str()))),
        }
    }

    pub fn number(&self, table: &Table, path: &str, key: &str) -> Result<f64, Error> {
        self.number_value(self.get(table, path, key)?, &join(path, key))
    }

    pub fn number_or(&self, table: &Table, path: &str, key: &str, default: f64) -> Result<f64, Error> {
        match table.get(key) {
            Some(v) => self.number_value(v, &join(path, key)),
            None => Ok(default),
        }
    }

    /// Three numbers, `[x, y, z]` (each a number or an expression).
    pub fn vector_value(&self, value: &Value, path: &str) -> Result<[f64; 3], Error> {
        match value {
            Value::Array(a) if a.len() == 3 => {
                let mut v = [0.0; 3];
                for (i, item) in a.iter().enumerate() {
                    v[i] = self.number_value(item, &format!("{path}[{i}]"))?;
                }
                Ok(v)
            }
            Value::String(s) => {
                crate::expr::parse_triple(s, "").map_err(|e| self.error(path, strip_field(e)))
            }
            _ => Err(self.error(path, "expected three numbers [x, y, z]")),
        }
    }

    pub fn vector(&self, table: &Table, path: &str, key: &str) -> Result<[f64; 3], Error> {
        self.vector_value(self.get(table, path, key)?, &join(path, key))
    }

    /// A colour or coefficient: one number (grey) or `[r, g, b]`; each finite and ≥ 0.
    pub fn colour_value(&self, value: &Value, path: &str) -> Result<[f64; 3], Error> {
        let c = match value {
            Value::Array(_) => self.vector_value(value, path)?,
            _ => [self.number_value(value, path)?; 3],
        };
        match c.iter().find(|v| **v < 0.0) {
            Some(v) => Err(self.error(path, format!("{v} is not allowed, expected a number ≥ 0"))),
            None => Ok(c),
        }
    }

    pub fn colour_or(
        &self,
        table: &Table,
        path: &str,
        key: &str,
        default: [f64; 3],
    ) -> Result<[f64; 3], Error> {
        match table.get(key) {
            Some(v) => self.colour_value(v, &join(path, key)),
            None => Ok(default),
        }
    }

    pub fn string<'a>(&self, table: &'a Table, path: &str, key: &str) -> Result<&'a str, Error> {
        match self.get(table, path, key)? {
            Value::String(s) => Ok(s),
            other => Err(self.error(
                &join(path, key),
                format!("expected a string, found {}", other.type_str()),
            )),
        }
    }

    pub fn string_or<'a>(
        &self,
        table: &'a Table,
        path: &str,
        key: &str,
        default: &'a str,
    ) -> Result<&'a str, Error> {
        if table.contains_key(key) {
            self.string(table, path, key)
        } else {
            Ok(default)
        }
    }

    pub fn boolean_or(&self, table: &Table, path: &str, key: &str, default: bool) -> Result<bool, Error> {
        match table.get(key) {
            None => Ok(default),
            Some(Value::Boolean(b)) => Ok(*b),
            Some(other) => Err(self.error(
                &join(path, key),
                format!("expected true or false, found {}", other.type_str()),
            )),
        }
    }

    /// A whole number in `min..=max`.
    pub fn integer_or(
        &self,
        table: &Table,
        path: &str,
        key: &str,
        default: i64,
        min: i64,
        max: i64,
    ) -> Result<i64, Error> {
        let field = join(path, key);
        let value = match table.get(key) {
            None => return Ok(default),
            Some(Value::Integer(i)) => *i,
            Some(other) => {
                return Err(self.error(
                    &field,
                    format!("expected a whole number, found {}", other.type_str()),
                ));
            }
        };
        if (min..=max).contains(&value) {
            Ok(value)
        } else {
            Err(self.error(
                &field,
                format!("{value} is out of range, expected {min} to {max}"),
            ))
        }
    }

    /// A sub-table (`[camera]`), or an empty one when absent.
    pub fn table_or_empty<'a>(
        &self,
        table: &'a Table,
        path: &str,
        key: &str,
    ) -> Result<Option<&'a Table>, Error> {
        match table.get(key) {
            None => Ok(None),
            Some(Value::Table(t)) => Ok(Some(t)),
            Some(other) => Err(self.error(
                &join(path, key),
                format!("expected a table, found {}", other.type_str()),
            )),
        }
    }

    /// An array of tables (`[[objects]]`), or none when absent.
    pub fn tables<'a>(&self, table: &'a Table, path: &str, key: &str) -> Result<Vec<&'a Table>, Error> {
        match table.get(key) {
            None => Ok(Vec::new()),
            Some(Value::Array(items)) => items
                .iter()
                .enumerate()
                .map(|(i, item)| match item {
                    Value::Table(t) => Ok(t),
                    _ => Err(self.error(&format!("{}[{i}]", join(path, key)), "expected a table")),
                })
                .collect(),
            Some(other) => Err(self.error(
                &join(path, key),
                format!("expected [[{key}]] tables, found {}", other.type_str()),
            )),
        }
    }

    /// Refuses keys a table does not know (a typo would otherwise be silently ignored).
    pub fn only_keys(&self, table: &Table, path: &str, known: &[&str]) -> Result<(), Error> {
        match table.keys().find(|k| !known.contains(&k.as_str())) {
            Some(k) => Err(self.error(
                &join(path, k),
                format!("unknown key, expected one of: {}", known.join(", ")),
            )),
            None => Ok(()),
        }
    }
}

/// A parser's message of several lines (`invalid array` / ``expected `]` ``) as one line, as
/// the exercise reader joins them (`invalid array; expected `]``).
fn one_line(message: &str) -> String {
    let parts: Vec<&str> = message.lines().map(str::trim).filter(|l| !l.is_empty()).collect();
    parts.join("; ")
}

/// The message of an expression error without its (empty) field prefix.
fn strip_field(error: Error) -> String {
    error.to_string().trim_start_matches(": ").to_string()
}

/// Maps `table.key` paths (with `[i]` for the i-th `[[array]]` table) to 1-based lines.
fn key_lines(text: &str) -> HashMap<String, usize> {
    let mut lines = HashMap::new();
    let mut counts: HashMap<String, usize> = HashMap::new();
    let mut current = String::new();
    for (i, raw) in text.lines().enumerate() {
        let line = raw.trim();
        if let Some(name) = line.strip_prefix("[[").and_then(|l| l.split("]]").next()) {
            let name = name.trim().to_string();
            let n = counts.entry(name.clone()).or_insert(0);
            current = format!("{name}[{n}]");
            *n += 1;
            lines.insert(current.clone(), i + 1);
        } else if let Some(name) = line.strip_prefix('[').and_then(|l| l.split(']').next()) {
            current = name.trim().to_string();
            lines.insert(current.clone(), i + 1);
        } else if let Some((key, _)) = line.split_once('=') {
            let key = key.trim().trim_matches('"');
            if !key.is_empty() && !key.starts_with('#') {
                lines.entry(join(&current, key)).or_insert(i + 1);
            }
        }
    }
    lines
}

#[cfg(test)]
mod tests {
    use super::*;

    const TEXT: &str = "title = \"x\"\n[camera]\neye = [0, 1, \"sqrt(4)\"]\nfov = -3\n\n[[objects]]\nmaterial = \"a\"\n[[objects]]\nmaterial = 3\n";

    #[test]
    fn fields_are_located_at_their_line_under_their_header() {
        let d = Document::parse("s.toml", TEXT).unwrap();
        assert_eq!(d.location("camera.eye"), "s.toml:3: camera.eye");
        assert_eq!(d.location("objects[1].material"), "s.toml:9: objects[1].material");
        assert_eq!(d.location("objects[1].missing"), "s.toml:8: objects[1].missing");
    }

    #[test]
    fn getters_read_expressions_and_name_the_line_on_error() {
        let d = Document::parse("s.toml", TEXT).unwrap();
        let camera = d.table_or_empty(&d.table, "", "camera").unwrap().unwrap();
        assert_eq!(d.vector(camera, "camera", "eye").unwrap(), [0.0, 1.0, 2.0]);
        let objects = d.tables(&d.table, "", "objects").unwrap();
        let err = d
            .string(objects[1], "objects[1]", "material")
            .unwrap_err()
            .to_string();
        assert!(err.starts_with("s.toml:9: objects[1].material"), "{err}");
        let err = d
            .colour_value(&Value::Integer(-3), "camera.fov")
            .unwrap_err()
            .to_string();
        assert!(err.contains("s.toml:4"), "{err}");
    }

    #[test]
    fn syntax_errors_name_the_line() {
        let err = Document::parse("bad.toml", "a = 1\nb = [1, 2\n")
            .err()
            .unwrap()
            .to_string();
        assert!(err.starts_with("bad.toml:"), "{err}");
        assert!(!err.contains('\n'), "{err}");
    }

    #[test]
    fn a_bom_and_classic_mac_line_endings_are_read_with_their_lines() {
        let d = Document::parse("s.toml", "\u{feff}title = \"x\"\r[camera]\rfov = -3\r").unwrap();
        assert_eq!(d.location("camera.fov"), "s.toml:3: camera.fov");
        let err = Document::parse("s.toml", "a = 1\rb = [1\r")
            .err()
            .unwrap()
            .to_string();
        assert!(err.starts_with("s.toml:3:1: "), "{err}");
    }
}
