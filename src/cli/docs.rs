//! `shadelab docs`: regenerates the handbook in `docs/` (pages and pictures).

use super::Outcome;
use clap::Args;
use shadelab::Error;
use shadelab::handbook::{Handbook, Sources};
use std::path::PathBuf;

#[derive(Args, Clone, Debug)]
pub struct DocsArgs {
    /// Where to write the handbook.
    #[arg(long, default_value = "docs")]
    pub out: PathBuf,
    /// The folder holding the meshes the pages show (teapot.obj).
    #[arg(long, default_value = "tests/meshes")]
    pub meshes: PathBuf,
    /// The folder holding the analyses' example scenes.
    #[arg(long, default_value = "exercises/scenes")]
    pub scenes: PathBuf,
}

pub fn run(args: &DocsArgs) -> Result<Outcome, Error> {
    let book = Handbook::generate(&Sources {
        meshes: args.meshes.clone(),
        scenes: args.scenes.clone(),
    })?;
    for path in book.write(&args.out)? {
        println!("wrote {}", path.display());
    }
    Ok(Outcome::Success)
}
