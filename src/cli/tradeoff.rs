//! `shadelab tradeoff [SCENE]`: the speed/accuracy sweep. Prints the aligned table with the
//! Pareto front marked, writes `results.csv`, `results.json` and `tradeoff.png` into `--out`,
//! and answers `--budget-ms` (most accurate within a time per frame) and `--max-error`
//! (cheapest under an RMS error). A progress bar on stderr while it runs (hidden when stderr
//! is not a terminal, or with `--quiet`).
//!
//! Exit: 0; 1 when `--budget-ms` or `--max-error` has no configuration that meets it; 2 on
//! bad input.

use super::Outcome;
use super::args::{InterpolationArg, ModelArg, PrecisionArg};
use super::files::{create_folder, load_scene};
use super::values::size;
use clap::Args;
use indicatif::{ProgressBar, ProgressStyle};
use shadelab::Error;
use shadelab::framebuffer::Framebuffer;
use shadelab::limits;
use shadelab::raster::Target;
use shadelab::render::{BAND_PIXELS, estimated_bytes};
use shadelab::tradeoff::{self, Config, SweepSpec, Timing, report};
use std::io::IsTerminal;
use std::path::PathBuf;

#[derive(Args, Clone, Debug)]
pub struct TradeoffArgs {
    /// A scene file (TOML); the embedded default scene when omitted.
    pub scene: Option<PathBuf>,
    /// Sweep this OBJ in the default set-up (no tessellation axis; errors against a fallback reference).
    #[arg(long, conflicts_with = "scene")]
    pub mesh: Option<PathBuf>,
    /// Shading models to sweep, comma-separated.
    #[arg(long, value_enum, value_delimiter = ',', default_value = "flat,gouraud,phong")]
    pub models: Vec<ModelArg>,
    /// Tessellation levels, comma-separated: factors on every primitive's counts (stacks, slices, divisions).
    #[arg(long, value_delimiter = ',', default_value = "0.5,1,2,4,8")]
    pub levels: Vec<f64>,
    /// Lighting precisions to sweep, comma-separated.
    #[arg(long, value_enum, value_delimiter = ',', default_value = "f32,f64")]
    pub precisions: Vec<PrecisionArg>,
    /// Interpolations to sweep, comma-separated.
    #[arg(long, value_enum, value_delimiter = ',', default_value = "linear,perspective")]
    pub interpolations: Vec<InterpolationArg>,
    /// Timed runs per configuration (the median is reported).
    #[arg(long, default_value_t = Timing::default().runs)]
    pub runs: u32,
    /// Untimed warm-up runs before the timed ones.
    #[arg(long, default_value_t = Timing::default().warmup)]
    pub warmup: u32,
    /// The most rounds of timing: every configuration in turn, per round (at least 3 unless
    /// fewer are asked for).
    #[arg(long, default_value_t = Timing::default().rounds)]
    pub rounds: u32,
    /// Stop the rounds once every configuration's round medians agree within this share
    /// (interquartile range / median).
    #[arg(long, default_value_t = Timing::default().spread)]
    pub spread: f64,
    /// Render at WIDTHxHEIGHT (or N for a square) instead of the scene's size.
    #[arg(long)]
    pub size: Option<String>,
    /// Folder for results.csv, results.json and tradeoff.png.
    #[arg(long, default_value = "out/tradeoff")]
    pub out: PathBuf,
    /// Answer: the most accurate configuration within this many ms per frame.
    #[arg(long, allow_negative_numbers = true)]
    pub budget_ms: Option<f64>,
    /// Answer: the cheapest configuration with RMS error at most this.
    #[arg(long, allow_negative_numbers = true)]
    pub max_error: Option<f64>,
    /// No progress bar.
    #[arg(long, short)]
    pub quiet: bool,
}

impl TradeoffArgs {
    fn spec(&self) -> Result<SweepSpec, Error> {
        Ok(SweepSpec {
            models: self.models.iter().map(|&m| m.into()).collect(),
            levels: self.levels.clone(),
            precisions: self.precisions.iter().map(|&p| p.into()).collect(),
            interpolations: self.interpolations.iter().map(|&i| i.into()).collect(),
            timing: Timing {
                runs: self.runs,
                warmup: self.warmup,
                rounds: self.rounds,
                spread: self.spread,
            },
            size: self.size.as_deref().map(|s| size(s, "--size")).transpose()?,
        })
    }
}

/// A finite, non-negative answer bound.
fn check_bound(flag: &str, value: Option<f64>) -> Result<(), Error> {
    match value {
        Some(v) if !(v.is_finite() && v >= 0.0) => Err(Error::number(flag, v, "a finite number ≥ 0")),
        _ => Ok(()),
    }
}

fn progress_bar(total: usize, quiet: bool) -> ProgressBar {
    if quiet || !std::io::stderr().is_terminal() {
        return ProgressBar::hidden();
    }
    let bar = ProgressBar::new(total as u64);
    if let Ok(style) = ProgressStyle::with_template("{bar:40} {pos}/{len} {elapsed} {msg}") {
        bar.set_style(style);
    }
    bar
}

fn label(c: &Config) -> String {
    format!(
        "{} level {} {} {}",
        c.model.name(),
        c.level,
        c.precision.name(),
        c.interpolation.name()
    )
}

pub fn run(args: &TradeoffArgs) -> Result<Outcome, Error> {
    check_bound("--budget-ms", args.budget_ms)?;
    check_bound("--max-error", args.max_error)?;
    let spec = args.spec()?;
    spec.validate()?;
    let scene = load_scene(args.scene.as_deref(), args.mesh.as_deref())?;
    // The reference and each configuration's framebuffer (reused), checked before the sweep.
    let (width, height, field) = match spec.size {
        Some((w, h)) => (w, h, "--size"),
        None => (scene.width, scene.height, "[image] width/height"),
    };
    let target = Target::new(width, height)?;
    let bytes = 2 * estimated_bytes::<Framebuffer>(target, u64::from(BAND_PIXELS));
    limits::check_memory(bytes, field, &format!("the sweep at {width} × {height}"))?;
    // Fail on an unwritable folder before the sweep, not after it.
    create_folder(&args.out)?;
    let bar = progress_bar(spec.configs().len() * spec.timing.rounds as usize, args.quiet);
    let sweep = tradeoff::run(&scene, &spec, &mut |done, c| {
        bar.set_position(done as u64);
        bar.set_message(label(c));
    });
    bar.finish_and_clear();
    let sweep = sweep?;
    for w in &sweep.warnings {
        eprintln!("shadelab: warning: {w}");
    }
    println!(
        "trade-off sweep of {} at {}x{}: {} configurations, interleaved in {} rounds (median of {} runs after {} warm-up a round; \
         time = median of the round medians, noise = their interquartile range)",
        sweep.scene,
        sweep.width,
        sweep.height,
        sweep.rows.len(),
        sweep.rows.first().map_or(0, |r| r.round_ms.len()),
        sweep.timing.runs,
        sweep.timing.warmup
    );
    println!(
        "errors against {}, over the pixels both cover, colours clamped to [0, 1];",
        sweep.reference.describe()
    );
    println!(
        "'>1/255': share of those pixels with a channel 2 or more 8-bit levels off; times depend on the machine\n"
    );
    print!("{}", report::table(&sweep));
    println!("\nPareto front (time against RMS; '*' above), fastest first:");
    for r in sweep.front() {
        println!("  {}", report::describe(r));
    }
    let written = report::write_all(&sweep, &args.out)?;
    println!(
        "\nwrote {}, {} and {}",
        written.csv.display(),
        written.json.display(),
        written.png.display()
    );
    answers(&sweep, args)
}

/// The `--budget-ms` and `--max-error` answers; `Wrong` when one has no configuration.
fn answers(sweep: &tradeoff::Sweep, args: &TradeoffArgs) -> Result<Outcome, Error> {
    let mut outcome = Outcome::Success;
    if let Some(budget) = args.budget_ms {
        match sweep.most_accurate_within(budget) {
            Some(r) => println!("most accurate within {budget} ms/frame: {}", report::describe(r)),
            None => {
                println!("no configuration with a known error renders within {budget} ms/frame");
                outcome = Outcome::Wrong;
            }
        }
    }
    if let Some(bound) = args.max_error {
        match sweep.cheapest_under_error(bound) {
            Some(r) => println!("cheapest with RMS error ≤ {bound}: {}", report::describe(r)),
            None => {
                println!("no configuration reaches RMS error ≤ {bound}");
                outcome = Outcome::Wrong;
            }
        }
    }
    Ok(outcome)
}
