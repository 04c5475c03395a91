//! Text files as users' editors write them.
//!
//! In: the text of a file (scene TOML, OBJ, ...). Out: the same text with a leading UTF-8
//! byte-order mark removed and every line ending (`\r\n`, or a lone `\r` as classic Mac OS
//! wrote) turned into `\n`, so that readers count lines alike and never glue the first line
//! to a BOM.

use std::borrow::Cow;

/// `text` without a leading BOM and with `\n` line endings only (borrowed when already so).
pub fn normalized(text: &str) -> Cow<'_, str> {
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    if text.contains('\r') {
        Cow::Owned(text.replace("\r\n", "\n").replace('\r', "\n"))
    } else {
        Cow::Borrowed(text)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn boms_go_and_every_line_ending_becomes_a_newline() {
        assert_eq!(normalized("\u{feff}v 0 0 0\nv 1 0 0"), "v 0 0 0\nv 1 0 0");
        assert_eq!(normalized("a\r\nb\rc\n"), "a\nb\nc\n");
        assert!(matches!(normalized("plain\ntext"), Cow::Borrowed(_)));
        // a BOM inside the text is content, not a mark
        assert_eq!(normalized("a\u{feff}b"), "a\u{feff}b");
    }
}
