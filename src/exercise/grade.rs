//! Grading a class: a CSV of submissions against an exercise, each student against their
//! own variant when the exercise has `[variants]`.
//!
//! In: an [`Exercise`] and CSV records (`csv.rs`): a header `student,[seed,]ID1,ID2,...`
//! (question ids, any subset, any order) and one row per student; fields may be quoted.
//! With variants, each row's numbers are those of its `seed` (a number, or any text,
//! hashed), or, with [`SeedFrom::Student`], of the student's name.
//! Out: per row a [`StudentGrade`] (right, wrong with its diagnosis, blank, unreadable, and
//! the score), handed to the caller as it is graded ([`Grader`]), and per question how many
//! got it right and the most common diagnosed mistakes ([`Summary`]); [`grade`] collects it
//! all into [`Grades`] (a table or JSON).
//!
//! Cost: the correct values are computed once per variant (cached by seed, at most
//! [`SHEETS_KEPT`] variants at a time); the mistakes' values only when a wrong answer needs
//! a diagnosis, once per question and variant. Rows are graded as they are read, so a
//! million rows need memory for one (and for the cached variants).
//!
//! Invariants: the file's structure must be right (an unknown id, a missing `student`
//! column, a `seed` column for an exercise without variants or none for one with them, an
//! extra field, an unclosed quote are errors naming the line); a student's unreadable answer
//! is not: it counts as wrong and is reported as unreadable.

use crate::error::{Error, excerpt};
use crate::exercise::check::{correct_value, judge_among};
use crate::exercise::csv::{Record, Records};
use crate::exercise::mistakes::{self, Mistakes, Outcome};
use crate::exercise::quantity::Value;
use crate::exercise::question::{Exercise, Question, read_value};
use crate::exercise::source::Source;
use crate::exercise::variants::generator::seed_of;
use crate::exercise::variants::{Variant, Variants};
use serde::Serialize;
use std::collections::{BTreeMap, HashMap};
use std::sync::{Arc, OnceLock};

/// One student's answer to one question.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(rename_all = "snake_case", tag = "result")]
pub enum Cell {
    Right {
        answer: String,
    },
    Wrong {
        answer: String,
        mistake: Option<crate::exercise::Mistake>,
        also: Option<crate::exercise::Mistake>,
    },
    Blank,
    Unreadable {
        answer: String,
    },
}

impl Cell {
    pub fn text(&self) -> String {
        match self {
            Cell::Right { .. } => "✓".into(),
            Cell::Wrong {
                mistake: Some(m),
                also,
                ..
            } => format!(
                "✗ {}",
                Mistakes {
                    first: *m,
                    second: *also
                }
                .short()
            ),
            Cell::Wrong { mistake: None, .. } => "✗".into(),
            Cell::Blank => "—".into(),
            Cell::Unreadable { .. } => "✗ unreadable".into(),
        }
    }

    fn diagnosed(&self) -> Option<Mistakes> {
        match self {
            Cell::Wrong {
                mistake: Some(m),
                also,
                ..
            } => Some(Mistakes {
                first: *m,
                second: *also,
            }),
            _ => None,
        }
    }
}

#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct StudentGrade {
    pub student: String,
    pub line: usize,
    /// The variant's seed, when the exercise has variants.
    pub seed: Option<u64>,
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
    /// Diagnosed mistakes (and pairs), most common first.
    pub mistakes: Vec<MistakeCount>,
    /// Wrong answers no known mistake explains.
    pub undiagnosed: usize,
}

#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct MistakeCount {
    pub mistake: crate::exercise::Mistake,
    pub also: Option<crate::exercise::Mistake>,
    pub description: String,
    pub count: usize,
}

/// What the whole class did.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Summary {
    pub summary: Vec<QuestionSummary>,
    pub students: usize,
    pub mean_score: f64,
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

/// Where a row's variant comes from.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum SeedFrom {
    /// The `seed` column (required when the exercise has variants).
    #[default]
    Column,
    /// The student's name, hashed (no seed column needed).
    Student,
}

/// A question graded for one variant: its value once, its mistakes' values when needed.
struct Key {
    question: usize,
    expected: Value,
    results: OnceLock<Vec<Outcome>>,
}

/// The keys of one variant (or of the exercise itself).
struct Sheet {
    exercise: Exercise,
    keys: Vec<Key>,
}

impl Sheet {
    fn new(exercise: Exercise, ids: &[String]) -> Result<Sheet, Error> {
        let keys = ids
            .iter()
            .map(|id| {
                let question = exercise
                    .questions
                    .iter()
                    .position(|q| &q.id == id)
                    .ok_or_else(|| Error::input(exercise.path.clone(), format!("no question `{id}`")))?;
                Ok(Key {
                    question,
                    expected: correct_value(&exercise.questions[question])?,
                    results: OnceLock::new(),
                })
            })
            .collect::<Result<Vec<_>, Error>>()?;
        Ok(Sheet { exercise, keys })
    }

    fn cell(&self, key: &Key, answer: &str) -> Cell {
        if answer.is_empty() {
            return Cell::Blank;
        }
        let question: &Question = &self.exercise.questions[key.question];
        let answer_text = excerpt(answer);
        let Ok(value) = read_value(question.kind(), answer, &question.id) else {
            return Cell::Unreadable { answer: answer_text };
        };
        if question.tolerance.accepts(value, key.expected) {
            return Cell::Right { answer: answer_text };
        }
        let results = key.results.get_or_init(|| mistakes::results(question));
        let verdict = judge_among(question, results, key.expected, value, answer);
        let first = verdict.diagnoses.first();
        Cell::Wrong {
            answer: answer_text,
            mistake: first.map(|d| d.mistake),
            also: first.and_then(|d| d.also),
        }
    }
}

/// Columns of the header.
struct Columns {
    seed: Option<usize>,
    /// `(column, id)`.
    questions: Vec<(usize, String)>,
    width: usize,
}

fn columns(exercise: &Exercise, path: &str, record: &Record) -> Result<Columns, Error> {
    let at = format!("{path}:{}", record.line);
    if !record.fields[0].eq_ignore_ascii_case("student") {
        return Err(Error::input(at, "the header's first column must be `student`"));
    }
    let mut seed = None;
    let mut questions: Vec<(usize, String)> = Vec::new();
    let mut seen: HashMap<&str, usize> = HashMap::new();
    for (i, id) in record.fields.iter().enumerate().skip(1) {
        let column = format!("{at}: column {}", i + 1);
        if let Some(first) = seen.insert(id.as_str(), i) {
            return Err(Error::input(
                column,
                format!("`{}` appears twice (also column {})", excerpt(id), first + 1),
            ));
        }
        if id.eq_ignore_ascii_case("seed") {
            seed = Some(i);
            continue;
        }
        if exercise.question(id).is_none() {
            return Err(Error::input(
                column,
                format!("no question `{}` in {}", excerpt(id), exercise.path),
            ));
        }
        questions.push((i, id.clone()));
    }
    Ok(Columns {
        seed,
        questions,
        width: record.fields.len(),
    })
}

/// How many variants' sheets [`Grader`] keeps at most: enough for the seeds a class shares,
/// and a memory bound for a million rows each with a seed of its own.
pub const SHEETS_KEPT: usize = 256;

/// Grades rows one at a time.
pub struct Grader<'a> {
    exercise: &'a Exercise,
    path: String,
    columns: Columns,
    variants: Option<Variants>,
    seed_from: SeedFrom,
    sheets: HashMap<Option<u64>, Arc<Sheet>>,
    tallies: Vec<Tally>,
    students: usize,
    score_sum: usize,
}

#[derive(Default)]
struct Tally {
    right: usize,
    wrong: usize,
    blank: usize,
    unreadable: usize,
    undiagnosed: usize,
    mistakes: BTreeMap<Mistakes, usize>,
}

impl<'a> Grader<'a> {
    /// Reads the header; checks the columns against the exercise.
    pub fn new(
        exercise: &'a Exercise,
        path: &str,
        header: &Record,
        seed_from: SeedFrom,
    ) -> Result<Self, Error> {
        let columns = columns(exercise, path, header)?;
        let variants = Variants::read(exercise)?;
        let at = format!("{path}:{}", header.line);
        match (&variants, columns.seed, seed_from) {
            (None, Some(column), _) => {
                return Err(Error::input(
                    format!("{at}: column {}", column + 1),
                    format!("a `seed` column, but {} has no [variants]", exercise.path),
                ));
            }
            (Some(_), None, SeedFrom::Column) => {
                return Err(Error::input(
                    at,
                    format!(
                        "{} has [variants]: add a `seed` column, or grade with --seed-from student",
                        exercise.path
                    ),
                ));
            }
            _ => {}
        }
        let tallies = (0..columns.questions.len()).map(|_| Tally::default()).collect();
        Ok(Grader {
            exercise,
            path: path.to_string(),
            columns,
            variants,
            seed_from,
            sheets: HashMap::new(),
            tallies,
            students: 0,
            score_sum: 0,
        })
    }

    /// The question ids graded, in column order.
    pub fn questions(&self) -> Vec<String> {
        self.columns.questions.iter().map(|(_, id)| id.clone()).collect()
    }

    fn sheet(&mut self, seed: Option<u64>) -> Result<Arc<Sheet>, Error> {
        if let Some(sheet) = self.sheets.get(&seed) {
            return Ok(sheet.clone());
        }
        // a class where every student has a seed of their own would otherwise keep one
        // exercise per row: the cache is bounded (dropping it costs time, never a result)
        if self.sheets.len() >= SHEETS_KEPT {
            self.sheets.clear();
        }
        let exercise = match (seed, &self.variants) {
            (Some(seed), Some(variants)) => {
                let Variant { exercise, .. } = variants.draw(self.exercise, seed)?;
                exercise
            }
            _ => self.exercise.clone(),
        };
        let sheet = Arc::new(Sheet::new(exercise, &self.questions())?);
        self.sheets.insert(seed, sheet.clone());
        Ok(sheet)
    }

    /// Grades one row.
    pub fn grade(&mut self, record: &Record) -> Result<StudentGrade, Error> {
        if record.fields.len() > self.columns.width {
            return Err(Error::input(
                format!("{}:{}", self.path, record.line),
                format!(
                    "{} fields, but the header has {}",
                    record.fields.len(),
                    self.columns.width
                ),
            ));
        }
        let field = |i: usize| record.fields.get(i).map_or("", |s| s.as_str());
        let student = field(0).to_string();
        let seed = match (&self.variants, self.seed_from, self.columns.seed) {
            (None, _, _) => None,
            (Some(_), SeedFrom::Student, _) => Some(seed_of(&student)),
            // an empty seed is the student's name, as `sheet` gives it
            (Some(_), SeedFrom::Column, Some(c)) if field(c).is_empty() => Some(seed_of(&student)),
            (Some(_), SeedFrom::Column, Some(c)) => Some(seed_of(field(c))),
            (Some(_), SeedFrom::Column, None) => None,
        };
        let sheet = self.sheet(seed)?;
        let cells: Vec<Cell> = self
            .columns
            .questions
            .iter()
            .zip(&sheet.keys)
            .map(|((column, _), key)| sheet.cell(key, field(*column)))
            .collect();
        for (tally, cell) in self.tallies.iter_mut().zip(&cells) {
            tally.add(cell);
        }
        let score = cells.iter().filter(|c| matches!(c, Cell::Right { .. })).count();
        self.students += 1;
        self.score_sum += score;
        Ok(StudentGrade {
            student,
            line: record.line,
            seed,
            cells,
            score,
        })
    }

    /// The per-question summary and the mean score.
    pub fn summary(&self) -> Summary {
        let summary = self
            .tallies
            .iter()
            .zip(&self.columns.questions)
            .map(|(t, (_, id))| {
                let quantity = self.exercise.question(id).expect("checked").quantity;
                t.summary(id, quantity)
            })
            .collect();
        Summary {
            summary,
            students: self.students,
            mean_score: match self.students {
                0 => 0.0,
                n => self.score_sum as f64 / n as f64,
            },
        }
    }
}

impl Tally {
    fn add(&mut self, cell: &Cell) {
        match cell {
            Cell::Right { .. } => self.right += 1,
            Cell::Blank => self.blank += 1,
            Cell::Unreadable { .. } => {
                self.wrong += 1;
                self.unreadable += 1;
            }
            Cell::Wrong { .. } => {
                self.wrong += 1;
                match cell.diagnosed() {
                    Some(m) => *self.mistakes.entry(m).or_default() += 1,
                    None => self.undiagnosed += 1,
                }
            }
        }
    }

    fn summary(&self, id: &str, quantity: crate::exercise::Quantity) -> QuestionSummary {
        let mut mistakes: Vec<MistakeCount> = self
            .mistakes
            .iter()
            .map(|(m, &count)| MistakeCount {
                mistake: m.first,
                also: m.second,
                description: m.describe(quantity),
                count,
            })
            .collect();
        mistakes.sort_by(|a, b| {
            b.count
                .cmp(&a.count)
                .then((a.mistake, a.also).cmp(&(b.mistake, b.also)))
        });
        QuestionSummary {
            id: id.to_string(),
            right: self.right,
            wrong: self.wrong,
            blank: self.blank,
            unreadable: self.unreadable,
            mistakes,
            undiagnosed: self.undiagnosed,
        }
    }
}

/// Grades every row of `records`, handing each graded row to `each`; returns the question
/// ids graded and the summary.
pub fn grade_records<R: std::io::BufRead>(
    exercise: &Exercise,
    mut records: Records<R>,
    seed_from: SeedFrom,
    mut each: impl FnMut(StudentGrade) -> Result<(), Error>,
) -> Result<(Vec<String>, Summary), Error> {
    let path = records.path().to_string();
    let head = records.next().transpose()?.ok_or_else(|| {
        Error::input(
            path.clone(),
            "the file is empty: expected a header `student,ID,...`",
        )
    })?;
    let mut grader = Grader::new(exercise, &path, &head, seed_from)?;
    for record in records {
        each(grader.grade(&record?)?)?;
    }
    Ok((grader.questions(), grader.summary()))
}

/// Grades every submission of a CSV already read.
pub fn grade(exercise: &Exercise, csv: &Source) -> Result<Grades, Error> {
    grade_with(exercise, csv, SeedFrom::Column)
}

/// [`grade`], with the variants' seeds taken as `seed_from` says.
pub fn grade_with(exercise: &Exercise, csv: &Source, seed_from: SeedFrom) -> Result<Grades, Error> {
    let mut students = Vec::new();
    let (questions, summary) = grade_records(
        exercise,
        Records::new(csv.text.as_bytes(), csv.path.clone()),
        seed_from,
        |s| {
            students.push(s);
            Ok(())
        },
    )?;
    Ok(Grades {
        exercise: exercise.path.clone(),
        submissions: csv.path.clone(),
        questions,
        students,
        summary: summary.summary,
        mean_score: summary.mean_score,
    })
}

/// Pads `rows` into aligned columns.
pub fn columns_text(rows: &[Vec<String>]) -> Vec<String> {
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

impl StudentGrade {
    /// The row of the table: the student, each cell, the score.
    pub fn row(&self, total: usize) -> Vec<String> {
        std::iter::once(self.student.clone())
            .chain(self.cells.iter().map(Cell::text))
            .chain(std::iter::once(format!("{}/{total}", self.score)))
            .collect()
    }
}

impl Summary {
    /// The lines after the table: the mean and the per-question summary.
    pub fn lines(&self, total: usize) -> Vec<String> {
        let n = self.students;
        let percent = if total == 0 {
            0.0
        } else {
            100.0 * self.mean_score / total as f64
        };
        let mut out = vec![
            format!(
                "{n} students, mean score {:.2}/{total} ({percent:.0}%)",
                self.mean_score
            ),
            String::new(),
            "Per question:".into(),
        ];
        for q in &self.summary {
            out.extend(q.lines(n));
        }
        out
    }
}

impl Grades {
    /// The per-student table and the per-question summary.
    pub fn table(&self) -> String {
        let total = self.questions.len();
        let head = [
            vec!["student".to_string()],
            self.questions.clone(),
            vec!["score".to_string()],
        ]
        .concat();
        let rows: Vec<Vec<String>> = std::iter::once(head)
            .chain(self.students.iter().map(|s| s.row(total)))
            .collect();
        let mut out = vec![
            format!("Grades: {} against {}", self.submissions, self.exercise),
            String::new(),
        ];
        out.extend(columns_text(&rows));
        out.push(String::new());
        let summary = Summary {
            summary: self.summary.clone(),
            students: self.students.len(),
            mean_score: self.mean_score,
        };
        out.extend(summary.lines(total));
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

    fn record(line: usize, fields: &[&str]) -> Record {
        Record {
            line,
            fields: fields.iter().map(|f| f.to_string()).collect(),
        }
    }

    #[test]
    fn a_seed_per_row_keeps_a_bounded_cache_and_the_same_grades() {
        let exercise = Exercise::read("exercises/variants/exercise1_variants.toml").unwrap();
        let header = record(1, &["student", "seed", "diffuse", "specular"]);
        let mut grader = Grader::new(&exercise, "class.csv", &header, SeedFrom::Column).unwrap();
        let first = grader.grade(&record(2, &["ada", "5", "0.7", "0.5"])).unwrap();
        for i in 0..2 * SHEETS_KEPT {
            let seed = (1000 + i).to_string();
            grader.grade(&record(3 + i, &["s", &seed, "0.7", "0.5"])).unwrap();
            assert!(
                grader.sheets.len() <= SHEETS_KEPT,
                "{} sheets kept",
                grader.sheets.len()
            );
        }
        // seed 5 was dropped from the cache and drawn again: the same numbers, the same grade
        assert!(!grader.sheets.contains_key(&Some(5)));
        let again = grader.grade(&record(2, &["ada", "5", "0.7", "0.5"])).unwrap();
        assert_eq!(first, again);
        assert_eq!(grader.summary().students, 2 * SHEETS_KEPT + 2);
    }
}
