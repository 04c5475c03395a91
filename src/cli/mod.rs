//! The command line: flags become validated configurations, each subcommand runs the
//! library and prints. Only this module knows clap.
//!
//! Exit codes: 0 success; 1 checked and found wrong (a wrong answer, a failed check);
//! 2 bad input or usage (clap's own usage errors exit 2 too).

mod analyze;
mod args;
mod bench;
mod check;
mod docs;
mod eval;
mod export;
mod files;
mod grade;
mod render;
mod scene;
mod serve;
mod sheet;
mod solve;
mod tradeoff;
mod values;
mod variant;
mod verify;

use clap::{Parser, Subcommand};
use shadelab::math::simd::Simd;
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
    /// The instruction set of the rendering loops (geometry, rasterizing, lighting, the
    /// resolve): baseline (SSE2), avx2 or avx512; avx2 when
    /// not given and the processor has it, else baseline. Every level gives the same images
    /// bit for bit; only the speed differs.
    #[arg(long, global = true, value_name = "LEVEL")]
    simd: Option<String>,
}

#[derive(Subcommand)]
#[allow(clippy::large_enum_variant)] // parsed once per run
enum Command {
    /// Evaluate the Phong model at one surface point and print every term.
    Eval(eval::EvalArgs),
    /// Solve an exercise file: a worked solution, question by question.
    Solve(solve::SolveArgs),
    /// Check answers to an exercise: exit 0 all right, 1 any wrong (with the diagnosed mistake).
    Check(check::CheckArgs),
    /// Grade a class's submissions (CSV) against an exercise (each student's own variant).
    Grade(grade::GradeArgs),
    /// Print one student's variant of an exercise (valid TOML for solve / check).
    Variant(variant::VariantArgs),
    /// Write a printable sheet per student of a roster, and the answer key.
    Sheet(sheet::SheetArgs),
    /// Export an exercise to a course platform (PrairieLearn).
    Export(export::ExportArgs),
    /// Render a scene (or the default, or an OBJ) with flat, Gouraud or Phong shading.
    Render(render::RenderArgs),
    /// Speed against accuracy: sweep model × tessellation × precision × interpolation.
    Tradeoff(tradeoff::TradeoffArgs),
    /// Regenerate the handbook in docs/ (pages and pictures).
    Docs(docs::DocsArgs),
    /// Measure the shading artefacts: Mach bands, highlight misses, T-vertex seams, averaged normals.
    Analyze(analyze::AnalyzeArgs),
    /// Time frames of a scene (median ms per frame after warm-up), as the peer harness does.
    Bench(bench::BenchArgs),
    /// The lecture's demo applet in the browser: a local web server (127.0.0.1:8080).
    Serve(serve::ServeArgs),
    /// Check another renderer's image against the reference and diagnose what it did differently.
    Verify(verify::VerifyArgs),
}

/// What a command found, beyond success.
pub enum Outcome {
    /// Everything fine.
    Success,
    /// Checked and found wrong (exit code 1).
    Wrong,
}

/// Runs the CLI and maps its outcome to the process exit code.
pub fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match cli
        .simd
        .as_deref()
        .map(|name| Simd::parse(name).and_then(Simd::choose))
    {
        Some(Err(error)) => Err(error),
        _ => run(cli.command),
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

/// Runs `command` (the main job when none).
fn run(command: Option<Command>) -> Result<Outcome, shadelab::Error> {
    match command {
        Some(Command::Eval(args)) => eval::run(&args),
        Some(Command::Solve(args)) => solve::run(&args),
        Some(Command::Check(args)) => check::run(&args),
        Some(Command::Grade(args)) => grade::run(&args),
        Some(Command::Variant(args)) => variant::run(&args),
        Some(Command::Sheet(args)) => sheet::run(&args),
        Some(Command::Export(args)) => export::run(&args),
        Some(Command::Render(args)) => render::run(&args),
        Some(Command::Tradeoff(args)) => tradeoff::run(&args),
        Some(Command::Docs(args)) => docs::run(&args),
        Some(Command::Analyze(args)) => analyze::run(&args),
        Some(Command::Bench(args)) => bench::run(&args),
        Some(Command::Serve(args)) => serve::run(&args),
        Some(Command::Verify(args)) => verify::run(&args),
        None => main_job(),
    }
}

/// Writes `(name, text)` files into `dir` (created if needed).
pub fn write_files(dir: &std::path::Path, files: &[(String, String)]) -> Result<(), shadelab::Error> {
    let io = |path: &std::path::Path, e: std::io::Error| shadelab::Error::Io {
        path: path.display().to_string(),
        message: e.to_string(),
    };
    std::fs::create_dir_all(dir).map_err(|e| io(dir, e))?;
    for (name, text) in files {
        let path = dir.join(name);
        std::fs::write(&path, text).map_err(|e| io(&path, e))?;
    }
    Ok(())
}

/// `cargo run --release` with no arguments: solves every bundled exercise, prints a
/// summary, and renders the default scene's `Flat | Gouraud | Phong` comparison into `out/`.
fn main_job() -> Result<Outcome, shadelab::Error> {
    println!("shadelab — the main job on the embedded defaults\n");
    let exercises = shadelab::exercise::bundled::all()?;
    let mut questions = 0;
    println!("Bundled exercises ({}), solved:", exercises.len());
    for exercise in &exercises {
        let solution = shadelab::exercise::solve(exercise)?;
        println!(
            "\n{} — {}",
            exercise.path,
            exercise.title.as_deref().unwrap_or("untitled")
        );
        for line in solution.summary() {
            println!("  {line}");
        }
        questions += solution.solutions.len();
    }
    println!(
        "\n{questions} questions in {} exercises solved; `shadelab solve FILE` shows the worked steps.",
        exercises.len()
    );
    println!("\nThe default scene (a sphere lit from the left over a floor) in the three shading models:");
    render::run(&render::RenderArgs::default_comparison())
}
