//! CSV as class lists and submissions are written: read record by record, never all at once.
//!
//! In: any [`BufRead`] (a file, standard input, a string) and the name to report it by.
//! Out: [`Record`]s (the fields and the line each starts on), one at a time, from
//! [`Records`]: commas, double quotes, `""` escapes, LF or CRLF line ends, quoted fields
//! spanning lines; blank lines are skipped, fields trimmed, a leading UTF-8 byte-order mark
//! dropped. A quoted field left open, or a file that is not UTF-8, is an error naming the line.
//!
//! Memory holds one record at a time, so a million rows stream in constant memory.

use crate::error::Error;
use crate::exercise::source::Source;
use std::io::BufRead;

/// One CSV record and the line it starts on.
#[derive(Clone, Debug, PartialEq)]
pub struct Record {
    pub line: usize,
    pub fields: Vec<String>,
}

/// The records of a CSV text, read as they are asked for.
pub struct Records<R: BufRead> {
    reader: R,
    path: String,
    line: usize,
    buffer: String,
    done: bool,
}

impl<R: BufRead> Records<R> {
    pub fn new(reader: R, path: impl Into<String>) -> Self {
        Records {
            reader,
            path: path.into(),
            line: 0,
            buffer: String::new(),
            done: false,
        }
    }

    pub fn path(&self) -> &str {
        &self.path
    }

    /// The next physical line (without its end), or `None` at the end.
    fn next_line(&mut self) -> Result<Option<String>, Error> {
        self.buffer.clear();
        let read = self.reader.read_line(&mut self.buffer).map_err(|e| {
            Error::input(
                format!("{}:{}", self.path, self.line + 1),
                format!("cannot read the line: {e}"),
            )
        })?;
        if read == 0 {
            return Ok(None);
        }
        self.line += 1;
        let mut text = self.buffer.as_str();
        if self.line == 1 {
            text = text.strip_prefix('\u{feff}').unwrap_or(text);
        }
        let text = text.strip_suffix('\n').unwrap_or(text);
        let text = text.strip_suffix('\r').unwrap_or(text);
        Ok(Some(text.to_string()))
    }

    /// The next record with a non-empty field, or `None` at the end.
    fn record(&mut self) -> Result<Option<Record>, Error> {
        loop {
            let Some(first) = self.next_line()? else {
                return Ok(None);
            };
            let start = self.line;
            let (mut fields, mut field) = (Vec::new(), String::new());
            let mut quoted = false;
            let mut text = first;
            loop {
                let mut chars = text.chars().peekable();
                while let Some(c) = chars.next() {
                    match (c, quoted) {
                        ('"', true) if chars.peek() == Some(&'"') => {
                            chars.next();
                            field.push('"');
                        }
                        ('"', true) => quoted = false,
                        ('"', false) if field.trim().is_empty() => quoted = true,
                        (',', false) => fields.push(std::mem::take(&mut field)),
                        _ => field.push(c),
                    }
                }
                if !quoted {
                    break;
                }
                match self.next_line()? {
                    Some(more) => {
                        field.push('\n');
                        text = more;
                    }
                    None => {
                        return Err(Error::input(
                            format!("{}:{start}", self.path),
                            "a quoted field is not closed",
                        ));
                    }
                }
            }
            fields.push(field);
            let fields: Vec<String> = fields.into_iter().map(|f| f.trim().to_string()).collect();
            if fields.iter().any(|f| !f.is_empty()) {
                return Ok(Some(Record { line: start, fields }));
            }
        }
    }
}

impl<R: BufRead> Iterator for Records<R> {
    type Item = Result<Record, Error>;

    fn next(&mut self) -> Option<Self::Item> {
        if self.done {
            return None;
        }
        let next = self.record().transpose();
        if matches!(next, None | Some(Err(_))) {
            self.done = true;
        }
        next
    }
}

/// Every record of a text already read.
pub fn read_csv(source: &Source) -> Result<Vec<Record>, Error> {
    Records::new(source.text.as_bytes(), source.path.clone()).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn csv_fields_may_be_quoted_with_commas_and_escaped_quotes() {
        let s = Source::new(
            "s.csv",
            "student,a\r\n\"Doe, J.\",\"0.5, 0.2, 0.1\"\n\nbo,\"say \"\"hi\"\"\"\n",
        );
        let r = read_csv(&s).unwrap();
        assert_eq!(r.len(), 3);
        assert_eq!(r[1].fields, vec!["Doe, J.", "0.5, 0.2, 0.1"]);
        assert_eq!(r[2].line, 4);
        assert_eq!(r[2].fields[1], "say \"hi\"");
        let err = read_csv(&Source::new("s.csv", "student\n\"open\n")).unwrap_err();
        assert!(err.to_string().starts_with("s.csv:2"), "{err}");
    }

    #[test]
    fn a_quoted_field_may_span_lines_and_a_byte_order_mark_is_dropped() {
        let text = "\u{feff}student,note\nann,\"two\nlines\"\nbo,x\n";
        let records: Vec<Record> = Records::new(text.as_bytes(), "m.csv")
            .map(Result::unwrap)
            .collect();
        assert_eq!(records[0].fields[0], "student");
        assert_eq!(records[1].fields[1], "two\nlines");
        assert_eq!(records[2].line, 4);
    }
}
