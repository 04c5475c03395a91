//! The command line: flags become validated configurations, each subcommand runs the
//! library and prints. Only this module knows clap.
//!
//! Exit codes: 0 success; 1 checked and found wrong (a wrong answer, a failed check);
//! 2 bad input or usage (clap's own usage errors exit 2 too).

mod bench;
mod eval;
mod render;
mod values;

use clap::{Parser, Subcommand};
use std::process::ExitCode;

#[derive(Parser)]
#[command(
    name = "shadelab",
    version,
    about = "Reference and verification toolkit for Phong illumination and flat / Gouraud / Phong shading",
    long_about = "Reference and verification toolkit for Phong illumination and flat / Gouraud / Phong \
shading, and an exercise solver. With no command it runs the main job: solves the bundled \
exercises and renders the default scene."
)]
struct Cli {
    #[command(subcommand)]
    command: Option<Command>,
}

#[derive(Subcommand)]
#[allow(clippy::large_enum_variant)] // parsed once per run; boxing buys nothing
enum Command {
    /// Evaluate the Phong model at one surface point and print every term.
    Eval(eval::EvalArgs),
    /// Render a scene (or the default, or an OBJ) with flat, Gouraud or Phong shading.
    Render(render::RenderArgs),
    /// Time frames of a scene (median ms per frame after warm-up), as the peer harness does.
    Bench(bench::BenchArgs),
}

/// What a command found, beyond success.
#[allow(dead_code)] // `Wrong` arrives with `check`
pub enum Outcome {
    /// Everything fine.
    Success,
    /// Checked and found wrong (exit code 1).
    Wrong,
}

/// Runs the CLI and maps its outcome to the process exit code.
pub fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match cli.command {
        Some(Command::Eval(args)) => eval::run(&args),
        Some(Command::Render(args)) => render::run(&args),
        Some(Command::Bench(args)) => bench::run(&args),
        None => main_job(),
    };
    match result {
        Ok(Outcome::Success) => ExitCode::SUCCESS,
        Ok(Outcome::Wrong) => ExitCode::from(1),
        Err(error) => {
            eprintln!("shadelab: error: {error}");
            ExitCode::from(2)
        }
    }
}

/// `cargo run --release` with no arguments.
fn main_job() -> Result<Outcome, shadelab::Error> {
    println!("shadelab — the main job on the embedded defaults\n");
    println!("Worked example: the lecture's Exercise 1 (I_p = 1, k_d = 1, k_s = 1, n = 2)");
    eval::run(&eval::EvalArgs::lecture_exercise_1())?;
    println!("\nThe default scene (a sphere lit from the left over a floor) in the three shading models:");
    render::run(&render::RenderArgs::default_comparison())
}
