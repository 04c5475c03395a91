//! Writing a variant's values into the exercise file, in place.
//!
//! In: the exercise's text as a `toml_edit` document, a given's dotted path
//! (`k_d`, `lights.1.direction`, `vertices.2.position`, `camera`; 1-based indices), a value.
//! Out: the document with that value replaced, its comments and layout kept.
//!
//! Invariant: only a key already written in `[givens]` is replaced (a variant changes the
//! numbers of the exercise, never its shape).

use toml_edit::{DocumentMut, Item, Value};

/// One step of a dotted path.
#[derive(Clone, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum Segment {
    Key(String),
    /// 0-based.
    Index(usize),
}

/// `lights.1.direction` → `[lights, #0, direction]`; a leading `givens.` is allowed.
pub fn parse_path(path: &str) -> Result<Vec<Segment>, String> {
    let path = path.strip_prefix("givens.").unwrap_or(path);
    let mut segments = Vec::new();
    for part in path.split('.') {
        if part.is_empty() {
            return Err(format!("`{path}` has an empty part"));
        }
        match part.parse::<usize>() {
            Ok(0) => return Err(format!("`{path}`: indices count from 1")),
            Ok(i) => segments.push(Segment::Index(i - 1)),
            Err(_) => segments.push(Segment::Key(part.to_string())),
        }
    }
    match segments.first() {
        Some(Segment::Key(_)) => Ok(segments),
        _ => Err(format!("`{path}` must start with the name of a given")),
    }
}

/// The canonical spelling of a path: `lights.1.direction`.
pub fn path_text(segments: &[Segment]) -> String {
    segments
        .iter()
        .map(|s| match s {
            Segment::Key(k) => k.clone(),
            Segment::Index(i) => (i + 1).to_string(),
        })
        .collect::<Vec<_>>()
        .join(".")
}

fn keep_decor(old: &Value, mut new: Value) -> Value {
    *new.decor_mut() = old.decor().clone();
    new
}

fn set_value(slot: &mut Value, path: &[Segment], value: &Value) -> bool {
    match (path, slot) {
        ([], slot) => {
            *slot = keep_decor(slot, value.clone());
            true
        }
        ([Segment::Key(k), rest @ ..], Value::InlineTable(t)) => {
            t.get_mut(k).is_some_and(|v| set_value(v, rest, value))
        }
        ([Segment::Index(i), rest @ ..], Value::Array(a)) => {
            a.get_mut(*i).is_some_and(|v| set_value(v, rest, value))
        }
        _ => false,
    }
}

fn set_item(slot: &mut Item, path: &[Segment], value: &Value) -> bool {
    match (path, slot) {
        ([], Item::Value(v)) => set_value(v, &[], value),
        (_, Item::Value(v)) => set_value(v, path, value),
        ([Segment::Key(k), rest @ ..], Item::Table(t)) => {
            t.get_mut(k).is_some_and(|item| set_item(item, rest, value))
        }
        ([Segment::Index(i), rest @ ..], Item::ArrayOfTables(a)) => a
            .get_mut(*i)
            .and_then(|t| match rest {
                [Segment::Key(k), more @ ..] => t.get_mut(k).map(|item| set_item(item, more, value)),
                _ => None,
            })
            .unwrap_or(false),
        _ => false,
    }
}

/// Replaces the value at `givens.<path>`; `false` when the file does not write that key.
pub fn set(document: &mut DocumentMut, path: &[Segment], value: &Value) -> bool {
    document
        .get_mut("givens")
        .is_some_and(|givens| set_item(givens, path, value))
}

#[cfg(test)]
mod tests {
    use super::*;

    const TEXT: &str = "[givens]\nk_d = 1 # the diffuse\ncamera = \"0, 1, 0\"\n[[givens.lights]]\nI_p = 1\n\
                        [[givens.lights]]\ndirection = [0, 1, 0]\n";

    #[test]
    fn values_are_replaced_in_place_with_their_comments() {
        let mut doc: DocumentMut = TEXT.parse().unwrap();
        assert!(set(&mut doc, &parse_path("k_d").unwrap(), &Value::from(0.5)));
        assert!(set(
            &mut doc,
            &parse_path("lights.2.direction").unwrap(),
            &Value::from("1, 1, 0")
        ));
        assert!(set(
            &mut doc,
            &parse_path("givens.camera").unwrap(),
            &Value::from("0, 2, 0")
        ));
        let text = doc.to_string();
        assert!(text.contains("k_d = 0.5 # the diffuse"), "{text}");
        assert!(text.contains("direction = \"1, 1, 0\""), "{text}");
        assert!(text.contains("camera = \"0, 2, 0\""), "{text}");
    }

    #[test]
    fn keys_the_file_does_not_write_are_refused() {
        let mut doc: DocumentMut = TEXT.parse().unwrap();
        assert!(!set(&mut doc, &parse_path("k_s").unwrap(), &Value::from(1)));
        assert!(!set(
            &mut doc,
            &parse_path("lights.3.I_p").unwrap(),
            &Value::from(1)
        ));
        assert!(parse_path("lights.0.I_p").is_err());
        assert!(parse_path("1.x").is_err());
    }
}
