//! `shadelab render`: a scene (or the embedded default, or any OBJ) in one shading model, or
//! the three side by side with `--compare`, written as PNG.

use super::Outcome;
use super::args::{InterpolationArg, ModelArg, PrecisionArg};
use super::files::{load_scene, output_or, prepare_with_warnings};
use super::values::size;
use clap::Args;
use shadelab::Error;
use shadelab::render::{Plan, PlanChoice, RenderOptions, compare, comparison_figure, reference, render};
use shadelab::shading::FlatRule;
use std::path::PathBuf;

#[derive(Args, Clone, Debug)]
pub struct RenderArgs {
    /// A scene file (TOML, see docs/scenes.md); the embedded default scene when omitted.
    pub scene: Option<PathBuf>,
    /// Render this OBJ with no scene file: a camera framing its bounding box, the default light and material.
    #[arg(long, conflicts_with = "scene")]
    pub mesh: Option<PathBuf>,
    /// The shading model (with --compare, all three).
    #[arg(long, value_enum, default_value_t = ModelArg::Phong)]
    pub model: ModelArg,
    /// The precision of the lighting arithmetic.
    #[arg(long, value_enum, default_value_t = PrecisionArg::F64)]
    pub precision: PrecisionArg,
    /// How attributes are interpolated across a polygon on screen.
    #[arg(long, value_enum, default_value_t = InterpolationArg::Linear)]
    pub interpolation: InterpolationArg,
    /// The three models side by side, labelled with their evaluation counts.
    #[arg(long)]
    pub compare: bool,
    /// The analytic reference instead: exact surfaces and normals of the primitives, lit in f64.
    #[arg(long, conflicts_with = "compare")]
    pub reference: bool,
    /// Flat shading with GL's provoking-vertex rule instead of the polygon centre.
    #[arg(long)]
    pub provoking_vertex: bool,
    /// Skip polygons facing away from the camera.
    #[arg(long)]
    pub cull: bool,
    /// Write 16 bits per channel.
    #[arg(long)]
    pub sixteen_bit: bool,
    /// Print the render plan (which terms and inputs the per-pixel code computes) first.
    #[arg(long)]
    pub explain: bool,
    /// Force the general lighting model at every point instead of the plan's specialized kernel.
    #[arg(long)]
    pub full_model: bool,
    /// Image size in pixels instead of the scene's: WIDTHxHEIGHT (640x480), or one number for a square.
    #[arg(long)]
    pub size: Option<String>,
    /// Output PNG (default out/render.png, or out/compare.png with --compare).
    #[arg(short, long)]
    pub output: Option<PathBuf>,
}

impl RenderArgs {
    /// `render --compare -o out/compare.png` on the default scene.
    pub fn default_comparison() -> Self {
        RenderArgs {
            scene: None,
            mesh: None,
            model: ModelArg::Phong,
            precision: PrecisionArg::F64,
            interpolation: InterpolationArg::Linear,
            compare: true,
            reference: false,
            provoking_vertex: false,
            cull: false,
            sixteen_bit: false,
            explain: false,
            full_model: false,
            size: None,
            output: Some(PathBuf::from("out/compare.png")),
        }
    }

    pub fn options(&self) -> RenderOptions {
        RenderOptions {
            model: self.model.into(),
            precision: self.precision.into(),
            interpolation: self.interpolation.into(),
            cull_back_faces: self.cull,
            flat_rule: if self.provoking_vertex {
                FlatRule::ProvokingVertex
            } else {
                FlatRule::Centre
            },
            plan: if self.full_model {
                PlanChoice::Full
            } else {
                PlanChoice::Specialized
            },
            bands: 0,
        }
    }
}

pub fn run(args: &RenderArgs) -> Result<Outcome, Error> {
    let mut scene = load_scene(args.scene.as_deref(), args.mesh.as_deref())?;
    if let Some(text) = &args.size {
        (scene.width, scene.height) = size(text, "--size")?;
    }
    let prepared = prepare_with_warnings(&scene)?;
    let options = args.options();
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
        let r = render(&prepared, &options)?;
        r.framebuffer.write_png(&output, args.sixteen_bit)?;
        println!(
            "{} shading, {}, {} interpolation: {} evaluations (1 per {}), {} pixels, {:.1} ms",
            r.options.model.title(),
            options.precision.name(),
            options.interpolation.name(),
            r.counts.evaluations,
            r.options.model.evaluated_per(),
            r.counts.pixels,
            r.seconds * 1e3
        );
        println!("wrote {}", output.display());
    }
    Ok(Outcome::Success)
}
