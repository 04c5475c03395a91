//! `shadelab check FILE --answer ID=VALUE ... [--answers FILE]`: right or wrong, and why.
//!
//! In: an exercise file and answers (numbers, fractions, expressions, `r,g,b`).
//! Out: one verdict per answer (the tolerance used; for a wrong one, the diagnosed mistake);
//! exit 0 when every answer is right, 1 when any is wrong, 2 for bad input.

use super::Outcome;
use clap::Args;
use shadelab::Error;
use shadelab::exercise::check::{parse_answer_flag, read_answers};
use shadelab::exercise::{Exercise, Source, check};

#[derive(Args, Clone, Debug)]
pub struct CheckArgs {
    /// The exercise file.
    pub file: String,
    /// An answer, `ID=VALUE` (e.g. `diffuse=sqrt(2)/2`, `total=0.5,0.2,0.1`). Repeat for many.
    #[arg(long = "answer", allow_hyphen_values = true)]
    pub answers: Vec<String>,
    /// A TOML file of answers, `ID = VALUE` per line.
    #[arg(long = "answers")]
    pub answers_file: Option<String>,
    /// One JSON object instead of the verdicts.
    #[arg(long)]
    pub json: bool,
}

pub fn run(args: &CheckArgs) -> Result<Outcome, Error> {
    let exercise = Exercise::read(&args.file)?;
    let mut answers = args
        .answers
        .iter()
        .map(|a| parse_answer_flag(a))
        .collect::<Result<Vec<_>, _>>()?;
    if let Some(path) = &args.answers_file {
        answers.extend(read_answers(&Source::read(path)?)?);
    }
    let verdicts = check(&exercise, &answers)?;
    let right = verdicts.iter().filter(|v| v.correct).count();
    if args.json {
        let value = serde_json::json!({ "exercise": exercise.path, "right": right,
            "total": verdicts.len(), "verdicts": verdicts });
        println!("{value}");
    } else {
        for line in verdicts.iter().flat_map(|v| v.lines()) {
            println!("{line}");
        }
        println!("{right}/{} right", verdicts.len());
    }
    Ok(if right == verdicts.len() {
        Outcome::Success
    } else {
        Outcome::Wrong
    })
}
