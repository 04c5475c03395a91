//! `shadelab sheet FILE --roster roster.csv -o DIR [--format md|html]`: a sheet per student.
//!
//! In: an exercise file, a roster CSV (`student[,seed]`), an output folder.
//! Out: `DIR/<student>.md` (or `.html`) with each student's own numbers, and
//! `DIR/answers.csv`, the answer key (`student,seed,<ids>`, which `grade` scores full marks).

use super::Outcome;
use clap::{Args, ValueEnum};
use shadelab::Error;
use shadelab::exercise::sheet::{Format, sheets};
use shadelab::exercise::{Exercise, Source};
use std::path::PathBuf;

#[derive(Clone, Copy, Debug, ValueEnum)]
pub enum SheetFormat {
    Md,
    Html,
}

#[derive(Args, Clone, Debug)]
pub struct SheetArgs {
    /// The exercise file.
    pub file: String,
    /// The class: a CSV with a `student` column and optionally a `seed` column.
    #[arg(long)]
    pub roster: String,
    /// The folder to write the sheets and answers.csv into (created if needed).
    #[arg(short = 'o', long = "out")]
    pub out: PathBuf,
    /// Markdown or HTML sheets.
    #[arg(long, value_enum, default_value = "md")]
    pub format: SheetFormat,
}

pub fn run(args: &SheetArgs) -> Result<Outcome, Error> {
    let exercise = Exercise::read(&args.file)?;
    let format = match args.format {
        SheetFormat::Md => Format::Markdown,
        SheetFormat::Html => Format::Html,
    };
    let written = sheets(&exercise, &Source::read(&args.roster)?, format)?;
    super::write_files(&args.out, &written.files)?;
    println!(
        "{} sheets and answers.csv written to {}",
        written.files.len() - 1,
        args.out.display()
    );
    Ok(Outcome::Success)
}
