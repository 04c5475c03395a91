//! `shadelab bench`: ms per frame of one scene in one model, measured like the peer harness
//! (`../shared/peers/mesa_render.py`): warm-up frames, then the median, minimum and maximum
//! of N frames. A frame is `render::render_as` on the prepared scene into the 8-bit picture
//! `render` writes (or, `--output framebuffer`, the linear framebuffer), reusing the previous
//! frame's (clear, geometry, rasterization, lighting, resolve); loading and preparing the
//! mesh are not timed. The loop is `tradeoff::measure_as`, the crate's one timing loop;
//! `--breakdown` adds the median time of each stage.

use super::Outcome;
use super::args::{ModelArg, PrecisionArg, TrianglesArg};
use super::files::load_scene;
use super::scene::sphere_scene;
use super::values::size;
use clap::Args;
use shadelab::Error;
use shadelab::framebuffer::{Export, Framebuffer, Picture};
use shadelab::limits;
use shadelab::raster::Target;
use shadelab::render::{BAND_PIXELS, Plan, PlanChoice, RenderOptions, Stages, estimated_bytes, prepare};
use shadelab::tradeoff::{Timing, measure_as, median};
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
    /// How triangles' rows get their values: exact barycentric weights, or the lecture's edges.
    #[arg(long, value_enum, default_value_t = TrianglesArg::Barycentric)]
    pub triangles: TrianglesArg,
    /// Bands of scanlines (0: as many as keep a band in cache, at least four per thread).
    #[arg(long, default_value_t = 0)]
    pub bands: u32,
    /// What a frame is rendered into: the 8-bit picture `render` writes (and GL reads back),
    /// or the linear f64 framebuffer the analyses read.
    #[arg(long, value_enum, default_value_t = OutputArg::Picture)]
    pub output: OutputArg,
    /// Also print where a frame's time goes, stage by stage (clear, geometry, raster,
    /// lighting, resolve), against the ~1 ms memory floor of a 1024² frame.
    #[arg(long)]
    pub breakdown: bool,
}

/// `--output` of `bench`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum OutputArg {
    /// 8-bit RGB, quantized band by band (3 bytes a pixel).
    Picture,
    /// Linear f64 colours and polygon ids (28 bytes a pixel).
    Framebuffer,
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
    options.triangle_setup = args.triangles.into();
    if args.full_model {
        options.plan = PlanChoice::Full;
    }
    // One timing loop for the crate (tradeoff's): each frame reuses the previous frame's
    // framebuffer, as the peer's OSMesa context reuses its buffers.
    let timing = Timing::once(
        u32::try_from(args.frames.max(1)).unwrap_or(u32::MAX),
        u32::try_from(args.warmup).unwrap_or(u32::MAX),
    );
    let target = Target::new(prepared.width, prepared.height)?;
    let (samples, stages, counts) = match args.output {
        OutputArg::Picture => {
            let bytes = estimated_bytes::<Picture>(target, u64::from(BAND_PIXELS));
            limits::check_memory(bytes, "--size", "bench")?;
            let m = measure_as::<Picture>(&prepared, &options, Export::default(), timing)?;
            (m.samples, m.stages, m.render.counts)
        }
        OutputArg::Framebuffer => {
            let bytes = estimated_bytes::<Framebuffer>(target, u64::from(BAND_PIXELS));
            limits::check_memory(bytes, "--size", "bench --output framebuffer")?;
            let m = measure_as::<Framebuffer>(&prepared, &options, (), timing)?;
            (m.samples, m.stages, m.render.counts)
        }
    };
    let mut ms: Vec<f64> = samples.iter().map(|s| s * 1e3).collect();
    ms.sort_by(f64::total_cmp);
    let kernel = if args.full_model || !Plan::of(&prepared).specializable() {
        "general"
    } else {
        "specialized"
    };
    println!(
        "SCENE: {} ({} polygons) {}x{} {} {} kernel={} triangles={} simd={} threads={}",
        prepared.name,
        prepared.polygon_count(),
        prepared.width,
        prepared.height,
        options.model.title(),
        options.precision.name(),
        kernel,
        options.triangle_setup.name(),
        shadelab::math::simd::Simd::chosen().name(),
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
        counts.pixels, counts.evaluations, counts.fragments
    );
    if args.breakdown {
        print!("{}", breakdown(&stages, ms[ms.len() / 2], target));
    }
    Ok(Outcome::Success)
}

/// The table of `bench --breakdown`: each stage's median over the timed frames (ms, as a
/// wall-clock equivalent), its share of the median frame, and the frame against the memory
/// floor (writing a frame's 8-bit colour and f32 depth once at ~10 GB/s: ~0.8 ms at 1024²).
fn breakdown(stages: &[Stages], frame_ms: f64, target: Target) -> String {
    let column = |f: fn(&Stages) -> f64| {
        let values: Vec<f64> = stages.iter().map(|s| f(s) * 1e3).collect();
        median(&values).unwrap_or(0.0)
    };
    let rows: [(&str, f64); 5] = [
        ("clear", column(|s| s.clear)),
        ("geometry", column(|s| s.geometry)),
        ("raster", column(|s| s.raster)),
        ("lighting", column(|s| s.lighting)),
        ("resolve", column(|s| s.resolve)),
    ];
    let floor_ms = target.pixel_count() as f64 * (4.0 + 4.0) / 10e9 * 1e3;
    let mut text = String::from("BREAKDOWN (median ms per frame, wall-clock equivalents)\n");
    text += &format!("  {:<10} {:>8} {:>7}\n", "stage", "ms", "share");
    for (name, value) in rows {
        text += &format!("  {name:<10} {value:>8.3} {:>6.1} %\n", 100.0 * value / frame_ms);
    }
    text += &format!("  {:<10} {frame_ms:>8.3}\n", "frame");
    text += &format!(
        "  {:<10} {floor_ms:>8.3}  (the frame is {:.1}× the floor)\n",
        "floor",
        frame_ms / floor_ms
    );
    text
}
