//! `shadelab bench`: ms per frame of one scene in one model, measured like the peer harness
//! (`../shared/peers/mesa_render.py`): warm-up frames, then the median, minimum and maximum
//! of N frames. A frame is `render::render_into` on the prepared scene, reusing the previous
//! frame's framebuffer (clear, geometry, rasterization, lighting); loading and preparing the
//! mesh are not timed. The loop is `tradeoff::measure`, the crate's one timing loop.

use super::Outcome;
use super::args::{ModelArg, PrecisionArg};
use super::files::load_scene;
use super::scene::sphere_scene;
use super::values::size;
use clap::Args;
use shadelab::Error;
use shadelab::render::{Plan, PlanChoice, RenderOptions, prepare};
use shadelab::tradeoff::{Timing, measure};
use std::path::PathBuf;

#[derive(Args, Clone, Debug)]
pub struct BenchArgs {
    /// A scene file; the embedded default scene when neither it, --mesh nor --sphere is given.
    pub scene: Option<PathBuf>,
    /// An OBJ in the peers' set-up (as `render --mesh`).
    #[arg(long, conflicts_with = "scene")]
    pub mesh: Option<PathBuf>,
    /// The peers' UV sphere, `SLICESxSTACKS` (e.g. 64x32), exact normals, in the peers' set-up.
    #[arg(long, conflicts_with_all = ["scene", "mesh"])]
    pub sphere: Option<String>,
    /// The shading model.
    #[arg(long, value_enum, default_value_t = ModelArg::Phong)]
    pub model: ModelArg,
    /// The precision of the lighting arithmetic.
    #[arg(long, value_enum, default_value_t = PrecisionArg::F32)]
    pub precision: PrecisionArg,
    /// Image size in pixels: WIDTHxHEIGHT (640x480), or one number for a square.
    #[arg(long, default_value = "1024x1024")]
    pub size: String,
    /// Frames timed.
    #[arg(long, default_value_t = 30)]
    pub frames: usize,
    /// Frames rendered before timing.
    #[arg(long, default_value_t = 3)]
    pub warmup: usize,
    /// Force the general lighting model at every point (no plan).
    #[arg(long)]
    pub full_model: bool,
    /// Bands of scanlines (0: four per thread).
    #[arg(long, default_value_t = 0)]
    pub bands: u32,
}

pub fn run(args: &BenchArgs) -> Result<Outcome, Error> {
    let mut scene = match &args.sphere {
        Some(spec) => sphere_scene(spec)?,
        None => load_scene(args.scene.as_deref(), args.mesh.as_deref())?,
    };
    (scene.width, scene.height) = size(&args.size, "--size")?;
    let prepared = prepare(&scene)?;
    let mut options = RenderOptions::new(args.model.into());
    options.precision = args.precision.into();
    options.bands = args.bands;
    if args.full_model {
        options.plan = PlanChoice::Full;
    }
    // One timing loop for the crate (tradeoff's): each frame reuses the previous frame's
    // framebuffer, as the peer's OSMesa context reuses its buffers.
    let timing = Timing {
        runs: u32::try_from(args.frames.max(1)).unwrap_or(u32::MAX),
        warmup: u32::try_from(args.warmup).unwrap_or(u32::MAX),
    };
    let measured = measure(&prepared, &options, timing)?;
    let mut ms: Vec<f64> = measured.samples.iter().map(|s| s * 1e3).collect();
    ms.sort_by(f64::total_cmp);
    let r = measured.render;
    let kernel = if args.full_model || !Plan::of(&prepared).specializable() {
        "general"
    } else {
        "specialized"
    };
    println!(
        "SCENE: {} ({} polygons) {}x{} {} {} kernel={} threads={}",
        prepared.name,
        prepared.polygon_count(),
        prepared.width,
        prepared.height,
        options.model.title(),
        options.precision.name(),
        kernel,
        rayon::current_num_threads()
    );
    println!(
        "RESULT: median {:.2} ms  min {:.2}  max {:.2}  ({} frames after {} warm-up)",
        ms[ms.len() / 2],
        ms[0],
        ms[ms.len() - 1],
        ms.len(),
        args.warmup
    );
    println!(
        "IMAGE: {} covered pixels, {} evaluations, {} fragments",
        r.counts.pixels, r.counts.evaluations, r.counts.fragments
    );
    Ok(Outcome::Success)
}
