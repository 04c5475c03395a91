//! Grading a class: a CSV of submissions against an exercise.
//!
//! In: an [`Exercise`] and a CSV [`Source`]: a header `student,ID1,ID2,...` (question ids, any
//! subset, any order) and one row per student; fields may be quoted (`"0.5,0.2,0.1"` for a
//! colour; `""` is a quote inside quotes).
//! Out: [`Grades`]: each student's cells (right, wrong with its diagnosis, blank, unreadable)
//! and score, and per question how many got it right and the most common diagnosed mistakes;
//! rendered as a table ([`Grades::table`]) or JSON.
//!
//! Invariants: the file's structure must be right (an unknown id, a missing `student` column,
//! an extra field, an unclosed quote are errors naming the line); a student's unreadable
//! answer is not: it counts as wrong and is reported as unreadable.

use crate::error::Error;
use crate::exercise::check::{correct_value, judge_among};
use crate::exercise::mistakes::{self, Mistake};
use crate::exercise::quantity::Value;
use crate::exercise::question::{Exercise, Question, read_value};
use crate::exercise::source::Source;
use serde::Serialize;
use std::collections::BTreeMap;

/// One CSV record and the line it starts on.
#[derive(Clone, Debug, PartialEq)]
pub struct Record {
    pub line: usize,
    pub fields: Vec<String>,
}

/// Reads CSV: commas, double quotes, `""` escapes, LF or CRLF; blank lines are skipped.
pub fn read_csv(source: &Source) -> Result<Vec<Record>, Error> {
    let mut records = Vec::new();
    let (mut fields, mut field) = (Vec::new(), String::new());
    let (mut quoted, mut line, mut start) = (false, 1, 1);
    let mut chars = source.text.chars().peekable();
    while let Some(c) = chars.next() {
        match (c, quoted) {
            ('"', true) if chars.peek() == Some(&'"') => {
                chars.next();
                field.push('"');
            }
            ('"', true) => quoted = false,
            ('"', false) if field.trim().is_empty() => quoted = true,
            (',', false) => fields.push(std::mem::take(&mut field)),
            ('\r', false) if chars.peek() == Some(&'\n') => {}
            ('\n', false) => {
                fields.push(std::mem::take(&mut field));
                push_record(&mut records, std::mem::take(&mut fields), start);
                line += 1;
                start = line;
            }
            ('\n', true) => {
                line += 1;
                field.push(c);
            }
            _ => field.push(c),
        }
    }
    if quoted {
        return Err(Error::input(source.line(start), "a quoted field is not closed"));
    }
    fields.push(field);
    push_record(&mut records, fields, start);
    Ok(records)
}

fn push_record(records: &mut Vec<Record>, fields: Vec<String>, line: usize) {
    let fields: Vec<String> = fields.into_iter().map(|f| f.trim().to_string()).collect();
    if fields.iter().any(|f| !f.is_empty()) {
        records.push(Record { line, fields });
    }
}

/// One student's answer to one question.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(rename_all = "snake_case", tag = "result")]
pub enum Cell {
    Right {
        answer: String,
    },
    Wrong {
        answer: String,
        mistake: Option<Mistake>,
    },
    Blank,
    Unreadable {
        answer: String,
    },
}

impl Cell {
    fn text(&self) -> String {
        match self {
            Cell::Right { .. } => "✓".into(),
            Cell::Wrong { mistake: Some(m), .. } => format!("✗ {}", m.short()),
            Cell::Wrong { mistake: None, .. } => "✗".into(),
            Cell::Blank => "—".into(),
            Cell::Unreadable { .. } => "✗ unreadable".into(),
        }
    }
}

#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct StudentGrade {
    pub student: String,
    pub line: usize,
    pub cells: Vec<Cell>,
    pub score: usize,
}

#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct QuestionSummary {
    pub id: String,
    pub right: usize,
    pub wrong: usize,
    pub blank: usize,
    pub unreadable: usize,
    /// Diagnosed mistakes, most common first.
    pub mistakes: Vec<MistakeCount>,
    /// Wrong answers no known mistake explains.
    pub undiagnosed: usize,
}

#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct MistakeCount {
    pub mistake: Mistake,
    pub description: String,
    pub count: usize,
}

#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Grades {
    pub exercise: String,
    pub submissions: String,
    pub questions: Vec<String>,
    pub students: Vec<StudentGrade>,
    pub summary: Vec<QuestionSummary>,
    pub mean_score: f64,
}

/// A question graded for the whole class: its value and its mistakes' values, once.
struct Key<'a> {
    question: &'a Question,
    expected: Value,
    results: Vec<(Mistake, Value)>,
}

impl Key<'_> {
    fn cell(&self, answer: &str) -> Cell {
        let answer = answer.to_string();
        if answer.is_empty() {
            return Cell::Blank;
        }
        let Ok(value) = read_value(self.question.kind(), &answer, &self.question.id) else {
            return Cell::Unreadable { answer };
        };
        let verdict = judge_among(self.question, &self.results, self.expected, value, &answer);
        match verdict.correct {
            true => Cell::Right { answer },
            false => Cell::Wrong {
                answer,
                mistake: verdict.diagnoses.first().map(|d| d.mistake),
            },
        }
    }
}

fn header<'a>(exercise: &'a Exercise, csv: &Source, record: &Record) -> Result<Vec<&'a Question>, Error> {
    let at = csv.line(record.line);
    if !record.fields[0].eq_ignore_ascii_case("student") {
        return Err(Error::input(at, "the header's first column must be `student`"));
    }
    let mut questions: Vec<&Question> = Vec::new();
    for (i, id) in record.fields.iter().enumerate().skip(1) {
        let q = exercise.question(id).ok_or_else(|| {
            Error::input(
                format!("{at}: column {}", i + 1),
                format!("no question `{id}` in {}", exercise.path),
            )
        })?;
        if questions.iter().any(|other| other.id == q.id) {
            return Err(Error::input(
                format!("{at}: column {}", i + 1),
                format!("`{id}` appears twice"),
            ));
        }
        questions.push(q);
    }
    Ok(questions)
}

/// Grades every submission.
pub fn grade(exercise: &Exercise, csv: &Source) -> Result<Grades, Error> {
    let records = read_csv(csv)?;
    let (head, rows) = records.split_first().ok_or_else(|| {
        Error::input(
            csv.path.clone(),
            "the file is empty: expected a header `student,ID,...`",
        )
    })?;
    let questions = header(exercise, csv, head)?;
    let keys = questions
        .iter()
        .map(|q| {
            Ok(Key {
                question: q,
                expected: correct_value(q)?,
                results: mistakes::results(q),
            })
        })
        .collect::<Result<Vec<_>, Error>>()?;
    let students = rows
        .iter()
        .map(|r| student(csv, &keys, r))
        .collect::<Result<Vec<_>, _>>()?;
    let mean_score = match students.len() {
        0 => 0.0,
        n => students.iter().map(|s| s.score).sum::<usize>() as f64 / n as f64,
    };
    Ok(Grades {
        exercise: exercise.path.clone(),
        submissions: csv.path.clone(),
        questions: questions.iter().map(|q| q.id.clone()).collect(),
        summary: keys
            .iter()
            .enumerate()
            .map(|(i, k)| summarize(k, i, &students))
            .collect(),
        students,
        mean_score,
    })
}

fn student(csv: &Source, keys: &[Key], record: &Record) -> Result<StudentGrade, Error> {
    if record.fields.len() > keys.len() + 1 {
        return Err(Error::input(
            csv.line(record.line),
            format!(
                "{} fields, but the header has {}",
                record.fields.len(),
                keys.len() + 1
            ),
        ));
    }
    let answer = |i: usize| record.fields.get(i + 1).map_or("", |s| s.as_str());
    let cells: Vec<Cell> = keys.iter().enumerate().map(|(i, k)| k.cell(answer(i))).collect();
    Ok(StudentGrade {
        student: record.fields[0].clone(),
        line: record.line,
        score: cells.iter().filter(|c| matches!(c, Cell::Right { .. })).count(),
        cells,
    })
}

fn summarize(key: &Key, index: usize, students: &[StudentGrade]) -> QuestionSummary {
    let cells: Vec<&Cell> = students.iter().map(|s| &s.cells[index]).collect();
    let count = |f: fn(&Cell) -> bool| cells.iter().filter(|c| f(c)).count();
    let mut tally: BTreeMap<Mistake, usize> = BTreeMap::new();
    for c in &cells {
        if let Cell::Wrong { mistake: Some(m), .. } = c {
            *tally.entry(*m).or_default() += 1;
        }
    }
    let mut mistakes: Vec<MistakeCount> = tally
        .into_iter()
        .map(|(mistake, count)| MistakeCount {
            mistake,
            description: mistake.describe(key.question.quantity),
            count,
        })
        .collect();
    mistakes.sort_by(|a, b| b.count.cmp(&a.count).then(a.mistake.cmp(&b.mistake)));
    QuestionSummary {
        id: key.question.id.clone(),
        right: count(|c| matches!(c, Cell::Right { .. })),
        wrong: count(|c| matches!(c, Cell::Wrong { .. } | Cell::Unreadable { .. })),
        blank: count(|c| matches!(c, Cell::Blank)),
        unreadable: count(|c| matches!(c, Cell::Unreadable { .. })),
        undiagnosed: count(|c| matches!(c, Cell::Wrong { mistake: None, .. })),
        mistakes,
    }
}

/// Pads `rows` into aligned columns.
fn columns(rows: &[Vec<String>]) -> Vec<String> {
    let widths: Vec<usize> = (0..rows[0].len())
        .map(|i| rows.iter().map(|r| r[i].chars().count()).max().unwrap_or(0))
        .collect();
    rows.iter()
        .map(|r| {
            let cells: Vec<String> = r
                .iter()
                .zip(&widths)
                .map(|(c, w)| format!("{c}{}", " ".repeat(w - c.chars().count())))
                .collect();
            cells.join("  ").trim_end().to_string()
        })
        .collect()
}

impl Grades {
    /// The per-student table and the per-question summary.
    pub fn table(&self) -> String {
        let total = self.questions.len();
        let mut rows = vec![
            [
                vec!["student".to_string()],
                self.questions.clone(),
                vec!["score".to_string()],
            ]
            .concat(),
        ];
        for s in &self.students {
            let cells = s.cells.iter().map(Cell::text);
            rows.push(
                std::iter::once(s.student.clone())
                    .chain(cells)
                    .chain(std::iter::once(format!("{}/{total}", s.score)))
                    .collect(),
            );
        }
        let mut out = vec![
            format!("Grades: {} against {}", self.submissions, self.exercise),
            String::new(),
        ];
        out.extend(columns(&rows));
        out.push(String::new());
        let n = self.students.len();
        let percent = if total == 0 {
            0.0
        } else {
            100.0 * self.mean_score / total as f64
        };
        out.push(format!(
            "{n} students, mean score {:.2}/{total} ({percent:.0}%)",
            self.mean_score
        ));
        out.push(String::new());
        out.push("Per question:".into());
        for q in &self.summary {
            out.extend(q.lines(n));
        }
        out.join("\n") + "\n"
    }

    pub fn json(&self) -> serde_json::Value {
        serde_json::to_value(self).expect("grades serialize")
    }
}

impl QuestionSummary {
    fn lines(&self, students: usize) -> Vec<String> {
        let mut head = format!(
            "  {}: {}/{students} right, {} wrong",
            self.id, self.right, self.wrong
        );
        if self.blank > 0 {
            head += &format!(", {} blank", self.blank);
        }
        if self.unreadable > 0 {
            head += &format!(" ({} unreadable)", self.unreadable);
        }
        let mut lines = vec![head];
        for m in &self.mistakes {
            lines.push(format!("      {} × {}", m.count, m.description));
        }
        if self.undiagnosed > 0 {
            lines.push(format!("      {} × no known mistake", self.undiagnosed));
        }
        lines
    }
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
}
