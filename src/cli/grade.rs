//! `shadelab grade FILE SUBMISSIONS.csv [--seed-from student] [--json]`: a class's answers,
//! scored and summarized, each student against their own variant when FILE has [variants].
//!
//! In: an exercise file and a CSV (`student,[seed,]ID1,ID2,...`; `-` for standard input),
//! read row by row.
//! Out: the table (per-student cells and scores, per-question summary with the most common
//! diagnosed mistakes), or JSON written as the rows are graded. Exit 0 once graded, 2 for
//! bad input.

use super::Outcome;
use clap::{Args, ValueEnum};
use shadelab::Error;
use shadelab::exercise::Exercise;
use shadelab::exercise::csv::Records;
use shadelab::exercise::grade::{SeedFrom, StudentGrade, grade_records};
use std::io::{BufRead, BufReader, Write};

#[derive(Clone, Copy, Debug, ValueEnum)]
pub enum SeedSource {
    /// The `seed` column.
    Column,
    /// The student's name (hashed), for a CSV without a `seed` column.
    Student,
}

#[derive(Args, Clone, Debug)]
pub struct GradeArgs {
    /// The exercise file.
    pub file: String,
    /// The submissions: a CSV with a header `student,ID1,ID2,...` and one row per student.
    pub submissions: String,
    /// Where each student's variant seed comes from (for an exercise with [variants]).
    #[arg(long, value_enum, default_value = "column")]
    pub seed_from: SeedSource,
    /// One JSON object instead of the table.
    #[arg(long)]
    pub json: bool,
}

fn open(path: &str) -> Result<Box<dyn BufRead>, Error> {
    if path == "-" {
        return Ok(Box::new(BufReader::new(std::io::stdin())));
    }
    let file = std::fs::File::open(path).map_err(|e| Error::Io {
        path: path.to_string(),
        message: e.to_string(),
    })?;
    Ok(Box::new(BufReader::with_capacity(1 << 16, file)))
}

fn io(e: std::io::Error) -> Error {
    Error::Io {
        path: "standard output".into(),
        message: e.to_string(),
    }
}

/// The table's rows, kept compact: the student and the cells' texts (a handful of distinct
/// strings, shared).
struct Table {
    rows: Vec<Vec<std::sync::Arc<str>>>,
    texts: std::collections::HashMap<String, std::sync::Arc<str>>,
}

impl Table {
    fn add(&mut self, row: Vec<String>) {
        let mut shared = Vec::with_capacity(row.len());
        for (i, cell) in row.into_iter().enumerate() {
            if i == 0 {
                shared.push(std::sync::Arc::from(cell.as_str()));
            } else {
                let text = self
                    .texts
                    .entry(cell.clone())
                    .or_insert_with(|| std::sync::Arc::from(cell.as_str()));
                shared.push(text.clone());
            }
        }
        self.rows.push(shared);
    }
}

pub fn run(args: &GradeArgs) -> Result<Outcome, Error> {
    let exercise = Exercise::read(&args.file)?;
    let seed_from = match args.seed_from {
        SeedSource::Column => SeedFrom::Column,
        SeedSource::Student => SeedFrom::Student,
    };
    let records = Records::new(open(&args.submissions)?, args.submissions.clone());
    let stdout = std::io::stdout();
    let mut out = std::io::BufWriter::new(stdout.lock());
    let mut table = Table {
        rows: Vec::new(),
        texts: Default::default(),
    };
    let mut first = true;
    let mut total = 0;
    let (questions, summary) = grade_records(&exercise, records, seed_from, |s: StudentGrade| {
        total = s.cells.len();
        if args.json {
            if first {
                let head = serde_json::json!({ "exercise": exercise.path, "submissions": args.submissions });
                let head = head.to_string();
                write!(out, "{},\"students\":[", &head[..head.len() - 1]).map_err(io)?;
            } else {
                write!(out, ",").map_err(io)?;
            }
            serde_json::to_writer(&mut out, &s).map_err(|e| io(e.into()))?;
        } else {
            table.add(s.row(total));
        }
        first = false;
        Ok(())
    })?;
    if args.json {
        if first {
            let head = serde_json::json!({ "exercise": exercise.path, "submissions": args.submissions });
            let head = head.to_string();
            write!(out, "{},\"students\":[", &head[..head.len() - 1]).map_err(io)?;
        }
        let tail = serde_json::json!({ "questions": questions, "summary": summary.summary, "mean_score": summary.mean_score });
        let tail = tail.to_string();
        writeln!(out, "],{}", &tail[1..]).map_err(io)?;
    } else {
        let head: Vec<String> = [
            vec!["student".to_string()],
            questions.clone(),
            vec!["score".to_string()],
        ]
        .concat();
        let width = |cell: &str| cell.chars().count();
        let mut widths: Vec<usize> = head.iter().map(|h| width(h)).collect();
        for row in &table.rows {
            for (w, cell) in widths.iter_mut().zip(row) {
                *w = (*w).max(width(cell));
            }
        }
        let line = |cells: &mut dyn Iterator<Item = &str>| {
            let padded: Vec<String> = cells
                .zip(&widths)
                .map(|(c, w)| format!("{c}{}", " ".repeat(w - width(c))))
                .collect();
            padded.join("  ").trim_end().to_string()
        };
        writeln!(out, "Grades: {} against {}\n", args.submissions, exercise.path).map_err(io)?;
        writeln!(out, "{}", line(&mut head.iter().map(String::as_str))).map_err(io)?;
        for row in &table.rows {
            writeln!(out, "{}", line(&mut row.iter().map(|c| &**c))).map_err(io)?;
        }
        writeln!(out).map_err(io)?;
        for text in summary.lines(questions.len()) {
            writeln!(out, "{text}").map_err(io)?;
        }
    }
    out.flush().map_err(io)?;
    Ok(Outcome::Success)
}
