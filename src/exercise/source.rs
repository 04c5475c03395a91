//! A text file being read, and the places in it.
//!
//! In: a path as the user typed it and the file's text.
//! Out: `path:line:column` locations for byte spans (from the TOML parser's spans), and
//! [`Error`]s that carry them.
//!
//! Invariant: lines and columns are 1-based; columns count characters, not bytes.

use crate::error::Error;
use std::ops::Range;

#[derive(Clone, Debug)]
pub struct Source {
    pub path: String,
    pub text: String,
}

impl Source {
    pub fn new(path: impl Into<String>, text: impl Into<String>) -> Self {
        Source {
            path: path.into(),
            text: text.into(),
        }
    }

    /// Reads a file; a missing or unreadable file is an [`Error::Io`].
    pub fn read(path: &str) -> Result<Self, Error> {
        std::fs::read_to_string(path)
            .map(|text| Source::new(path, text))
            .map_err(|e| Error::Io {
                path: path.to_string(),
                message: e.to_string(),
            })
    }

    /// `line:column` of a byte offset.
    pub fn line_column(&self, offset: usize) -> (usize, usize) {
        let offset = offset.min(self.text.len());
        let before = self.text.get(..offset).unwrap_or(&self.text);
        let line = before.matches('\n').count() + 1;
        let column = before.rsplit('\n').next().map_or(0, |l| l.chars().count()) + 1;
        (line, column)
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

    /// A TOML parse error at its span.
    pub fn toml_error(&self, error: &toml::de::Error) -> Error {
        let location = match error.span() {
            Some(span) => self.location(&span),
            None => self.path.clone(),
        };
        Error::input(location, error.message().trim().replace('\n', "; "))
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
    }
}
