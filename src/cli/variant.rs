//! `shadelab variant FILE --seed SEED [--json]`: one student's exercise.
//!
//! In: an exercise file with `[variants]`, a seed (a number, or any text: hashed).
//! Out: the concrete exercise (valid TOML that `solve` and `check` read: pipe it into
//! `shadelab solve -`), or with `--json` an object with the seed, the draws it took, the
//! values drawn and that TOML.

use super::Outcome;
use clap::Args;
use shadelab::Error;
use shadelab::exercise::Exercise;
use shadelab::exercise::variants::generator::seed_of;
use shadelab::exercise::variants::{values_map, variant};

#[derive(Args, Clone, Debug)]
pub struct VariantArgs {
    /// The exercise file (with a [variants] table).
    pub file: String,
    /// The seed: a whole number, or any text (a student's name), hashed with FNV-1a.
    #[arg(long)]
    pub seed: String,
    /// One JSON object (seed, attempts, values, exercise) instead of the TOML.
    #[arg(long)]
    pub json: bool,
}

pub fn run(args: &VariantArgs) -> Result<Outcome, Error> {
    let exercise = Exercise::read(&args.file)?;
    let drawn = variant(&exercise, seed_of(&args.seed))?;
    if args.json {
        let value = serde_json::json!({
            "file": exercise.path,
            "seed": drawn.seed,
            "attempts": drawn.attempts,
            "values": values_map(&drawn),
            "exercise": drawn.text,
        });
        println!("{value}");
    } else {
        print!("{}", drawn.text);
    }
    Ok(Outcome::Success)
}
