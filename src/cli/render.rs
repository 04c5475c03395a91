//! `shadelab render`: a scene (or the embedded default, or any OBJ) in one shading model, or
//! the three side by side with `--compare`, written as PNG.

use super::Outcome;
use super::args::{InterpolationArg, ModelArg, PrecisionArg, TrianglesArg};
use super::files::{output_or, prepare_with_warnings};
use super::scene::SceneArgs;
use clap::Args;
use shadelab::Error;
use shadelab::conventions::Conventions;
use shadelab::framebuffer::{Framebuffer, Picture};
use shadelab::limits;
use shadelab::raster::Target;
use shadelab::render::{
    BAND_PIXELS, Plan, PlanChoice, Prepared, RenderOptions, compare, comparison_figure, estimated_bytes,
    reference, render, render_picture,
};
use shadelab::shading::ShadingModel;
use std::path::PathBuf;

#[derive(Args, Clone, Debug)]
pub struct RenderArgs {
    #[command(flatten)]
    pub scene: SceneArgs,
    /// The shading model (phong unless a peer's JSON names its mode).
    #[arg(long, value_enum)]
    pub model: Option<ModelArg>,
    /// The precision the lighting runs in.
    #[arg(long, value_enum, default_value_t = PrecisionArg::F64)]
    pub precision: PrecisionArg,
    /// Interpolation across polygons (the `interpolation` convention; screen-linear is the lecture's).
    #[arg(long, value_enum)]
    pub interpolation: Option<InterpolationArg>,
    /// The three models side by side, labelled with their evaluation counts.
    #[arg(long)]
    pub compare: bool,
    /// The analytic reference instead: exact surfaces and normals of the primitives, lit in f64.
    #[arg(long, conflicts_with = "compare")]
    pub reference: bool,
    /// Flat shading with GL's provoking-vertex rule (the last vertex, lit with its own normal unless --flat-normal face).
    #[arg(long)]
    pub provoking_vertex: bool,
    /// Skip polygons facing away from the camera.
    #[arg(long)]
    pub cull: bool,
    /// How triangles' rows get their values (within 1e-10 of each other; the bundled renders are byte-identical; docs/benchmarks.md).
    #[arg(long, value_enum, default_value_t = TrianglesArg::Barycentric)]
    pub triangles: TrianglesArg,
    /// Write 16 bits per channel.
    #[arg(long)]
    pub sixteen_bit: bool,
    /// Print the render plan (which terms and inputs the per-pixel code computes) first.
    #[arg(long)]
    pub explain: bool,
    /// Force the general lighting model at every point instead of the plan's specialized kernel.
    #[arg(long)]
    pub full_model: bool,
    /// Output PNG (default out/render.png, or out/compare.png with --compare).
    #[arg(short, long)]
    pub output: Option<PathBuf>,
}

impl RenderArgs {
    /// `render --compare -o out/compare.png` on the default scene.
    pub fn default_comparison() -> Self {
        RenderArgs {
            scene: SceneArgs::default(),
            model: None,
            precision: PrecisionArg::F64,
            interpolation: None,
            compare: true,
            reference: false,
            provoking_vertex: false,
            cull: false,
            triangles: TrianglesArg::Barycentric,
            sixteen_bit: false,
            explain: false,
            full_model: false,
            output: Some(PathBuf::from("out/compare.png")),
        }
    }

    /// The conventions with this command's own flags (`--interpolation`, `--provoking-vertex`).
    pub fn conventions(&self, mut conventions: Conventions) -> Conventions {
        if let Some(i) = self.interpolation {
            let value = match i {
                InterpolationArg::Linear => "linear",
                InterpolationArg::Perspective => "perspective",
            };
            conventions.set("interpolation", value).expect("a known value");
        }
        if self.provoking_vertex {
            conventions.set("flat_rule", "provoking").expect("a known value");
            if self.scene.flat_normal.is_none() {
                // GL_FLAT: the provoking vertex lit with its own normal.
                conventions
                    .set("flat_normal", "provoking")
                    .expect("a known value");
            }
        }
        conventions
    }

    pub fn options(&self, model: ShadingModel, conventions: &Conventions) -> RenderOptions {
        let mut options = RenderOptions::new(model).with_conventions(conventions);
        options.precision = self.precision.into();
        options.cull_back_faces = self.cull;
        options.triangle_setup = self.triangles.into();
        options.plan = if self.full_model {
            PlanChoice::Full
        } else {
            PlanChoice::Specialized
        };
        options
    }
}

/// Refuses, before anything is allocated, an image whose render would not fit in the memory
/// available (exit 2 naming the size's field).
fn check_memory(args: &RenderArgs, prepared: &Prepared) -> Result<(), Error> {
    let target = Target::new(prepared.width, prepared.height)?;
    let pixels = target.pixel_count() as u64;
    let (bytes, what) = if args.reference {
        // the framebuffer and its 8- or 16-bit copy for the PNG
        (
            estimated_bytes::<Framebuffer>(target, u64::from(BAND_PIXELS)) + 6 * pixels,
            "the reference",
        )
    } else if args.compare {
        // three pictures, the figure (three wide) and its panels' copies
        (
            3 * estimated_bytes::<Picture>(target, u64::from(BAND_PIXELS)) + 18 * pixels,
            "--compare",
        )
    } else if args.sixteen_bit {
        (
            estimated_bytes::<Framebuffer>(target, u64::from(BAND_PIXELS)) + 6 * pixels,
            "a 16-bit render",
        )
    } else {
        (
            estimated_bytes::<Picture>(target, u64::from(BAND_PIXELS)),
            "this render",
        )
    };
    limits::check_memory(
        bytes,
        args.scene.size_field(),
        &format!("{what} of {} × {}", target.width(), target.height()),
    )
}

pub fn run(args: &RenderArgs) -> Result<Outcome, Error> {
    // only PNG is written: refuse another name before any work (out.jpg would hold PNG bytes)
    if let Some(output) = &args.output {
        shadelab::output::check_extension(output, "png", "--output")?;
    }
    // A peer's JSON draws the peer's picture: its declared conventions unless overridden.
    let resolved = args.scene.resolve(true)?;
    let conventions = args.conventions(resolved.conventions);
    let mut scene = resolved.scene;
    scene.apply_conventions(&conventions);
    let model = args
        .model
        .map(ShadingModel::from)
        .or(resolved.model)
        .unwrap_or(ShadingModel::Phong);
    let prepared = prepare_with_warnings(&scene)?;
    let options = args.options(model, &conventions);
    let export = conventions.export();
    check_memory(args, &prepared)?;
    if args.explain {
        println!("{}", Plan::of(&prepared));
        if args.full_model {
            println!("  (--full-model: the general kernel runs instead)");
        }
    }
    if args.reference {
        let output = output_or(args.output.as_deref(), "out/reference.png");
        let fb = reference(&prepared)?;
        fb.write_png(&output, args.sixteen_bit)?;
        println!(
            "analytic reference: {} pixels on the exact surfaces, lit in f64",
            fb.covered_count()
        );
        println!("wrote {}", output.display());
    } else if args.compare {
        let output = output_or(args.output.as_deref(), "out/compare.png");
        let renders = compare(&prepared, &options)?;
        comparison_figure(&renders).write_png(&output)?;
        for r in &renders {
            println!(
                "{:<8} {:>8} evaluations {:<16} {:>8} pixels  {:>8.1} ms",
                r.options.model.title(),
                r.counts.evaluations,
                format!("(1 per {})", r.options.model.evaluated_per()),
                r.counts.pixels,
                r.seconds * 1e3
            );
        }
        println!("wrote {}", output.display());
    } else {
        let output = output_or(args.output.as_deref(), "out/render.png");
        // 8-bit: each band quantized as it is drawn (no linear framebuffer is kept)
        let r = if args.sixteen_bit {
            let r = render(&prepared, &options)?;
            r.framebuffer.write_png(&output, true)?;
            (r.counts, r.options, r.seconds)
        } else {
            let r = render_picture(&prepared, &options, export)?;
            r.framebuffer.write_png(&output)?;
            (r.counts, r.options, r.seconds)
        };
        let (counts, rendered, seconds) = r;
        println!(
            "{} shading, {}, {} interpolation (conventions: {}): {} evaluations (1 per {}), {} pixels, {:.1} ms",
            rendered.model.title(),
            options.precision.name(),
            options.interpolation.name(),
            conventions,
            counts.evaluations,
            rendered.model.evaluated_per(),
            counts.pixels,
            seconds * 1e3
        );
        println!("wrote {}", output.display());
    }
    Ok(Outcome::Success)
}
