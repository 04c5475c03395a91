//! Printable exercise sheets, one per student with their own numbers, and the answer key.
//!
//! In: an exercise (with `[variants]`, or without: everyone then gets the same numbers), a
//! roster CSV (`student` column, optional `seed` column; a student without a seed gets the
//! hash of their name, as `grade --seed-from student` does), a [`Format`].
//! Out: [`Sheets`]: one file per student (`<name>.md` or `.html`: the title, the source, the
//! givens as written in their variant, the conventions, the questions) and `answers.csv`
//! (`student,seed,<ids>`: every answer at full precision, so that grading the key itself
//! scores everyone full marks).
//!
//! Invariants: every file name is the student's name with anything but letters, digits,
//! `-` and `_` replaced by `_`; two students with the same file name are an error naming
//! the roster's line.

use crate::error::{Error, excerpt};
use crate::exercise::csv::{Record, Records};
use crate::exercise::quantity::Value;
use crate::exercise::question::Exercise;
use crate::exercise::solution::solve;
use crate::exercise::source::Source;
use crate::exercise::variants::Variants;
use crate::exercise::variants::generator::seed_of;
use std::collections::HashMap;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Format {
    Markdown,
    Html,
}

impl Format {
    pub fn extension(self) -> &'static str {
        match self {
            Format::Markdown => "md",
            Format::Html => "html",
        }
    }
}

/// Files to write: `(name, text)`.
#[derive(Clone, Debug, PartialEq)]
pub struct Sheets {
    pub files: Vec<(String, String)>,
}

/// The givens of an exercise file as written: `(key, value)`, a light or a vertex per row.
pub fn written_givens(text: &str) -> Vec<(String, String)> {
    let Ok(document) = text.parse::<toml_edit::DocumentMut>() else {
        return Vec::new();
    };
    let Some(givens) = document.get("givens").and_then(|g| g.as_table_like()) else {
        return Vec::new();
    };
    let value_text = |item: &toml_edit::Item| match item.as_value() {
        Some(v) => {
            let mut v = v.clone();
            v.decor_mut().clear();
            v.to_string()
        }
        None => item.to_string().trim().to_string(),
    };
    let mut rows = Vec::new();
    for (key, item) in givens.iter() {
        match item {
            toml_edit::Item::ArrayOfTables(tables) => {
                for (i, t) in tables.iter().enumerate() {
                    let parts: Vec<String> = t
                        .iter()
                        .map(|(k, v)| format!("{k} = {}", value_text(v)))
                        .collect();
                    rows.push((format!("{key}.{}", i + 1), parts.join("; ")));
                }
            }
            other => rows.push((key.to_string(), value_text(other))),
        }
    }
    rows
}

fn slug(name: &str) -> String {
    name.chars()
        .map(|c| {
            if c.is_alphanumeric() || c == '-' || c == '_' {
                c
            } else {
                '_'
            }
        })
        .collect()
}

/// `text` safe inside HTML (an element's text or an attribute's quoted value).
pub(crate) fn escape(text: &str) -> String {
    text.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// A value for a CSV cell at full precision: `0.7071067811865476`, `"0.1, 0.2, 0.3"`.
pub fn csv_value(value: Value) -> String {
    match value {
        Value::Boolean(b) => b.to_string(),
        Value::Scalar(x) => x.to_string(),
        other => {
            let parts: Vec<String> = other.components().iter().map(f64::to_string).collect();
            format!("\"{}\"", parts.join(", "))
        }
    }
}

/// The answer the question asks for, in words: "a number", "three numbers (x, y, z)".
fn answer_hint(value: Value) -> &'static str {
    match value {
        Value::Scalar(_) => "a number",
        Value::Vector(_) => "a vector (x, y, z)",
        Value::Colour(_) => "a colour (r, g, b), or one number for grey",
        Value::Boolean(_) => "yes or no",
    }
}

struct Student {
    name: String,
    seed: u64,
    line: usize,
}

fn roster(source: &Source) -> Result<Vec<Student>, Error> {
    let mut records = Records::new(source.text.as_bytes(), source.path.clone());
    let head: Record = records.next().transpose()?.ok_or_else(|| {
        Error::input(
            source.path.clone(),
            "the roster is empty: expected a header `student[,seed]`",
        )
    })?;
    let find = |name: &str| head.fields.iter().position(|f| f.eq_ignore_ascii_case(name));
    let student = find("student").ok_or_else(|| {
        Error::input(
            source.line(head.line),
            "the roster's header has no `student` column",
        )
    })?;
    let seed = find("seed");
    let mut out: Vec<Student> = Vec::new();
    let mut files: HashMap<String, usize> = HashMap::new();
    for record in records {
        let record = record?;
        let field = |i: usize| record.fields.get(i).map_or("", |s| s.as_str());
        let name = field(student).to_string();
        if name.is_empty() {
            return Err(Error::input(
                source.line(record.line),
                "a row without a student's name",
            ));
        }
        if let Some(first) = files.insert(slug(&name), record.line) {
            return Err(Error::input(
                source.line(record.line),
                format!("`{}` gives the same file name as line {first}", excerpt(&name)),
            ));
        }
        let seed = match seed.map(field).filter(|s| !s.is_empty()) {
            Some(text) => seed_of(text),
            None => seed_of(&name),
        };
        out.push(Student {
            name,
            seed,
            line: record.line,
        });
    }
    Ok(out)
}

fn markdown(
    exercise: &Exercise,
    student: &Student,
    givens: &[(String, String)],
    answers: &[Value],
) -> String {
    let mut out = format!(
        "# {}\n\n**Student:** {} · **variant:** seed {}\n\n",
        exercise.title.as_deref().unwrap_or("Exercise"),
        student.name,
        student.seed
    );
    if let Some(s) = &exercise.source {
        out += &format!("Source: {s}\n\n");
    }
    if let Some(n) = &exercise.note {
        out += &format!("{}\n\n", n.trim());
    }
    let conventions = exercise.conventions.written();
    if !conventions.is_empty() {
        out += &format!("Conventions: {}\n\n", conventions.join(", "));
    }
    out += "## Given\n\n| given | value |\n|---|---|\n";
    for (k, v) in givens {
        out += &format!("| `{k}` | `{}` |\n", v.replace('|', "\\|"));
    }
    out += "\n## Questions\n\n";
    for (i, (q, value)) in exercise.questions.iter().zip(answers).enumerate() {
        let text = q.prompt();
        out += &format!("{}. **{}** — {text}", i + 1, q.id);
        if !q.overrides.is_empty() {
            out += &format!(" (with {})", q.overrides.join(", "));
        }
        out += &format!(
            "\n\n   Answer ({}): ______________________\n\n",
            answer_hint(*value)
        );
    }
    out
}

fn html(exercise: &Exercise, student: &Student, givens: &[(String, String)], answers: &[Value]) -> String {
    let title = escape(exercise.title.as_deref().unwrap_or("Exercise"));
    let mut out = format!(
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head><meta charset=\"utf-8\"><title>{title}</title></head>\n<body>\n\
         <h1>{title}</h1>\n<p><strong>Student:</strong> {} · <strong>variant:</strong> seed {}</p>\n",
        escape(&student.name),
        student.seed
    );
    if let Some(s) = &exercise.source {
        out += &format!("<p>Source: {}</p>\n", escape(s));
    }
    if let Some(n) = &exercise.note {
        out += &format!("<p>{}</p>\n", escape(n.trim()));
    }
    out += "<h2>Given</h2>\n<table>\n";
    for (k, v) in givens {
        out += &format!(
            "<tr><td><code>{}</code></td><td><code>{}</code></td></tr>\n",
            escape(k),
            escape(v)
        );
    }
    out += "</table>\n<h2>Questions</h2>\n<ol>\n";
    for (q, value) in exercise.questions.iter().zip(answers) {
        let text = q.prompt();
        out += &format!("<li><strong>{}</strong> — {}", escape(&q.id), escape(&text));
        if !q.overrides.is_empty() {
            out += &format!(" (with {})", escape(&q.overrides.join(", ")));
        }
        out += &format!(
            "<br>Answer ({}): ______________________</li>\n",
            answer_hint(*value)
        );
    }
    out + "</ol>\n</body>\n</html>\n"
}

/// One sheet per student of `roster`, and the answer key.
pub fn sheets(exercise: &Exercise, roster_csv: &Source, format: Format) -> Result<Sheets, Error> {
    let students = roster(roster_csv)?;
    let variants = Variants::read(exercise)?;
    let ids: Vec<&str> = exercise.questions.iter().map(|q| q.id.as_str()).collect();
    let mut key = format!("student,seed,{}\n", ids.join(","));
    let mut files = Vec::new();
    for student in &students {
        let (concrete, text) = match &variants {
            Some(v) => {
                let drawn = v
                    .draw(exercise, student.seed)
                    .map_err(|e| e.within(&roster_csv.line(student.line)))?;
                (drawn.exercise, drawn.text)
            }
            None => (exercise.clone(), exercise.file.text.clone()),
        };
        let solution = solve(&concrete)?;
        let answers: Vec<Value> = solution.solutions.iter().map(|s| s.value).collect();
        let givens = written_givens(&text);
        let sheet = match format {
            Format::Markdown => markdown(&concrete, student, &givens, &answers),
            Format::Html => html(&concrete, student, &givens, &answers),
        };
        files.push((format!("{}.{}", slug(&student.name), format.extension()), sheet));
        let name = if student.name.contains([',', '"']) {
            format!("\"{}\"", student.name.replace('"', "\"\""))
        } else {
            student.name.clone()
        };
        let cells: Vec<String> = answers.iter().map(|v| csv_value(*v)).collect();
        key += &format!("{name},{},{}\n", student.seed, cells.join(","));
    }
    files.push(("answers.csv".to_string(), key));
    Ok(Sheets { files })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_givens_are_listed_as_written() {
        let text = "[givens]\nk_d = 0.7 # diffuse\nnormal = \"0, 1, 0\"\n[[givens.lights]]\ndirection = [1, 1, 0]\nI_p = 1\n";
        let rows = written_givens(text);
        assert_eq!(rows[0], ("k_d".to_string(), "0.7".to_string()));
        assert_eq!(
            rows[2],
            (
                "lights.1".to_string(),
                "direction = [1, 1, 0]; I_p = 1".to_string()
            )
        );
    }

    #[test]
    fn file_names_keep_only_safe_characters() {
        assert_eq!(slug("Doe, J."), "Doe__J_");
        assert_eq!(slug("ana-maria_2"), "ana-maria_2");
    }
}
