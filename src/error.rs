//! The crate's typed error.
//!
//! In: what went wrong and where (a flag, a field, a file and line).
//! Out: [`Error`], whose `Display` is the one-line message a user sees; the CLI maps every
//! variant to exit code 2 (bad input).
//!
//! Invariant: each message names the place the bad value came from (`--normal`,
//! `exercise1.toml:12:5: givens.light`, `teapot.obj:311`) and what was expected.

use std::fmt;

/// Why a vector cannot be used as a direction.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum VectorProblem {
    ZeroLength,
    NotFinite,
}

impl fmt::Display for VectorProblem {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            VectorProblem::ZeroLength => "a zero-length vector has no direction",
            VectorProblem::NotFinite => "a vector component is NaN or infinite",
        })
    }
}

#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum Error {
    /// A direction that is zero-length or not finite.
    #[error("{field}: {problem}")]
    InvalidVector { field: String, problem: VectorProblem },
    /// A number outside its allowed range (negative coefficient, NaN, infinity, ...).
    #[error("{field}: {} is not allowed, expected {expected}", number_text(*value))]
    InvalidNumber {
        field: String,
        value: f64,
        expected: String,
    },
    /// An expression (`sqrt(3)/2`) that cannot be read (a long one is quoted cut, see [`excerpt`]).
    #[error("{field}: cannot read `{}`: {message}", excerpt(input))]
    Expression {
        field: String,
        input: String,
        message: String,
    },
    /// Bad content of a file or an argument, at a location such as `path:line:column`.
    #[error("{location}: {message}")]
    Input { location: String, message: String },
    /// A file that cannot be read or written.
    #[error("{path}: {message}")]
    Io { path: String, message: String },
}

impl Error {
    /// Shorthand for [`Error::Input`].
    pub fn input(location: impl Into<String>, message: impl Into<String>) -> Self {
        Error::Input {
            location: location.into(),
            message: message.into(),
        }
    }

    /// Shorthand for [`Error::InvalidNumber`].
    pub fn number(field: impl Into<String>, value: f64, expected: impl Into<String>) -> Self {
        Error::InvalidNumber {
            field: field.into(),
            value,
            expected: expected.into(),
        }
    }

    /// The same error with its field or location prefixed by `context`
    /// (e.g. the file name in front of a field path).
    pub fn within(self, context: &str) -> Self {
        let join = |inner: String| format!("{context}: {inner}");
        match self {
            Error::InvalidVector { field, problem } => Error::InvalidVector {
                field: join(field),
                problem,
            },
            Error::InvalidNumber {
                field,
                value,
                expected,
            } => Error::InvalidNumber {
                field: join(field),
                value,
                expected,
            },
            Error::Expression {
                field,
                input,
                message,
            } => Error::Expression {
                field: join(field),
                input,
                message,
            },
            Error::Input { location, message } => Error::Input {
                location: join(location),
                message,
            },
            Error::Io { path, message } => Error::Io {
                path: join(path),
                message,
            },
        }
    }
}

pub type Result<T, E = Error> = std::result::Result<T, E>;

/// A number as a message shows it: plainly in the usual range (`0.25`, `-3`, `16384`), in
/// scientific notation beyond (`1e-200`, `3.4e300`), never as hundreds of digits.
pub fn number_text(value: f64) -> String {
    let size = value.abs();
    if size == 0.0 || !size.is_finite() || (1e-6..1e16).contains(&size) {
        format!("{value}")
    } else {
        format!("{value:e}")
    }
}

/// The most characters of a user's input that a message quotes.
pub const MAX_QUOTED_CHARS: usize = 80;

/// `text` as a message quotes it: whole up to [`MAX_QUOTED_CHARS`] characters, else its
/// first ones followed by `…` and the total length, on one line (line breaks shown as `⏎`),
/// so that a 100 KB line of input never becomes a 100 KB message.
pub fn excerpt(text: &str) -> String {
    let one_line = |s: &str| s.replace("\r\n", "⏎").replace(['\n', '\r'], "⏎");
    let count = text.chars().count();
    if count <= MAX_QUOTED_CHARS {
        return one_line(text);
    }
    let head: String = text.chars().take(MAX_QUOTED_CHARS - 1).collect();
    format!("{}… ({count} characters)", one_line(&head))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn excerpt_keeps_short_text_and_cuts_long_text_to_one_short_line() {
        assert_eq!(excerpt("sqrt(3)/2"), "sqrt(3)/2");
        assert_eq!(excerpt("a\nb"), "a⏎b");
        let long = "(".repeat(100_000);
        let cut = excerpt(&long);
        assert!(cut.chars().count() < MAX_QUOTED_CHARS + 30, "{cut}");
        assert!(cut.ends_with("… (100000 characters)"), "{cut}");
        assert!(!excerpt(&"x\n".repeat(100)).contains('\n'));
    }

    #[test]
    fn numbers_in_messages_are_short_at_any_magnitude() {
        assert_eq!(number_text(0.25), "0.25");
        assert_eq!(number_text(-16384.0), "-16384");
        assert_eq!(number_text(1e-200), "1e-200");
        assert_eq!(number_text(f64::MAX), "1.7976931348623157e308");
        assert_eq!(number_text(f64::NAN), "NaN");
        let e = Error::number("camera far", 3.5e-250, "a number > near").to_string();
        assert!(e.contains(" 3.5e-250 ") && e.len() < 80, "{e}");
    }

    #[test]
    fn expression_errors_quote_long_inputs_cut() {
        let e = Error::Expression {
            field: "--kd".into(),
            input: "1+".repeat(10_000),
            message: "the expression ends too early".into(),
        };
        let text = e.to_string();
        assert!(
            text.len() < 200 && text.starts_with("--kd: cannot read `1+1+"),
            "{text}"
        );
    }
}
