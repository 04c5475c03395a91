//! `shadelab grade FILE SUBMISSIONS.csv`: a class's answers, scored and summarized.
//!
//! In: an exercise file and a CSV (`student,ID1,ID2,...`), `--json`.
//! Out: the library's table (per-student cells and scores, per-question summary with the most
//! common diagnosed mistakes), or its JSON. Exit 0 once graded, 2 for bad input.

use super::Outcome;
use clap::Args;
use shadelab::Error;
use shadelab::exercise::{Exercise, Source, grade};

#[derive(Args, Clone, Debug)]
pub struct GradeArgs {
    /// The exercise file.
    pub file: String,
    /// The submissions: a CSV with a header `student,ID1,ID2,...` and one row per student.
    pub submissions: String,
    /// One JSON object instead of the table.
    #[arg(long)]
    pub json: bool,
}

pub fn run(args: &GradeArgs) -> Result<Outcome, Error> {
    let exercise = Exercise::read(&args.file)?;
    let grades = grade(&exercise, &Source::read(&args.submissions)?)?;
    if args.json {
        println!("{}", grades.json());
    } else {
        print!("{}", grades.table());
    }
    Ok(Outcome::Success)
}
