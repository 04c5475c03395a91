//! `shadelab solve FILE`: the worked solution of every question of an exercise.
//!
//! In: an exercise file, `--json`. Out: the library's solution text, or its JSON.

use super::Outcome;
use clap::Args;
use shadelab::Error;
use shadelab::exercise::{Exercise, solve};

#[derive(Args, Clone, Debug)]
pub struct SolveArgs {
    /// The exercise file (TOML; see exercises/README.md).
    pub file: String,
    /// One JSON object instead of the worked solution.
    #[arg(long)]
    pub json: bool,
}

pub fn run(args: &SolveArgs) -> Result<Outcome, Error> {
    let solution = solve(&Exercise::read(&args.file)?)?;
    if args.json {
        println!("{}", solution.json());
    } else {
        print!("{}", solution.text());
    }
    Ok(Outcome::Success)
}
