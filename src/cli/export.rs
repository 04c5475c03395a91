//! `shadelab export prairielearn FILE -o DIR [--variants N]`: an exercise as a PrairieLearn
//! question (`info.json`, `question.html`, `server.py` with N precomputed variants).

use super::Outcome;
use clap::{Args, Subcommand};
use shadelab::Error;
use shadelab::exercise::Exercise;
use shadelab::exercise::prairielearn::export;
use std::path::PathBuf;

#[derive(Args, Clone, Debug)]
pub struct ExportArgs {
    #[command(subcommand)]
    pub target: ExportTarget,
}

#[derive(Subcommand, Clone, Debug)]
pub enum ExportTarget {
    /// A PrairieLearn question directory.
    Prairielearn(PrairieLearnArgs),
}

#[derive(Args, Clone, Debug)]
pub struct PrairieLearnArgs {
    /// The exercise file.
    pub file: String,
    /// The question directory to write (created if needed).
    #[arg(short = 'o', long = "out")]
    pub out: PathBuf,
    /// How many variants to precompute (seeds 0 … N−1); 1 when the file has no [variants].
    #[arg(long, default_value_t = 50)]
    pub variants: usize,
}

pub fn run(args: &ExportArgs) -> Result<Outcome, Error> {
    let ExportTarget::Prairielearn(args) = &args.target;
    let exercise = Exercise::read(&args.file)?;
    let written = export(&exercise, args.variants)?;
    super::write_files(&args.out, &written.files)?;
    println!(
        "PrairieLearn question written to {} ({})",
        args.out.display(),
        written
            .files
            .iter()
            .map(|(n, _)| n.as_str())
            .collect::<Vec<_>>()
            .join(", ")
    );
    Ok(Outcome::Success)
}
