//! The render loop: the shading model and the lighting kernel are chosen once, then the
//! geometry pass projects, clips and culls every polygon (and the model lights what it lights
//! before rasterizing: flat's polygons, Gouraud's vertices) in parallel, and bands of scanlines
//! (`band.rs`) rasterize in parallel through the model's span sink (and, for Phong, light each
//! visible pixel once).
//!
//! In: a [`Prepared`] scene and [`RenderOptions`] (model, precision, culling, plan choice,
//! bands, and the conventions: interpolation, flat rule and normal, clamp, fill rule, pixel
//! centre; see `docs/conventions.md`). Out: a [`Render`]: the framebuffer, the evaluation
//! counts, the time.
//!
//! The path of the options: [`render_into`] matches the model (one type per model:
//! [`Flat`], [`Gouraud`], [`Phong`]), [`in_precision`] the precision, [`with_plan_kernel`] the
//! kernel (`with_kernel!`), and [`draw`], compiled for that model, precision and kernel, runs
//! the passes.
//!
//! Lighting and the interpolation of attributes along spans run in the precision asked for
//! (f64 the reference, f32 the fast path); geometry, clipping, edge interpolation and depth
//! run in f64. The image does not depend on the number of bands or threads.

use super::band::{self, BandCounts};
use super::bins::Banding;
use super::geometry::{self, Geometry, ScreenRules};
use super::output::{Band, Output};
use super::plan::{Plan, PlanChoice, kernel_inputs};
use super::prepare::Prepared;
use crate::conventions::Conventions;
use crate::framebuffer::{Export, Framebuffer, Picture};
use crate::math::{Real, Rgb};
use crate::raster::{FillRule, Interpolation, PixelCentre, Rasterizer, Target, TriangleSetup};
use crate::shading::kernel::with_kernel;
use crate::shading::{
    Clamp, Counts, Evaluations, Flat, FlatNormal, FlatRule, Gouraud, Kernel, Model, Object, Phong, Record,
    ShadingModel,
};
use rayon::prelude::*;
use serde::Serialize;
use std::time::Instant;

#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default, Serialize, PartialOrd, Ord)]
#[serde(rename_all = "lowercase")]
pub enum Precision {
    F32,
    #[default]
    F64,
}

impl Precision {
    pub fn name(self) -> &'static str {
        match self {
            Precision::F32 => "f32",
            Precision::F64 => "f64",
        }
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct RenderOptions {
    pub model: ShadingModel,
    pub precision: Precision,
    pub interpolation: Interpolation,
    /// Skip polygons facing away from the camera (off by default).
    pub cull_back_faces: bool,
    pub flat_rule: FlatRule,
    /// The normal flat shading lights with (the face normal by default).
    pub flat_normal: FlatNormal,
    /// Where colours are clamped: at export (default) or per vertex before interpolation (GL).
    pub clamp: Clamp,
    /// Who owns a pixel centre on an edge: the top-left rule (default) or GL's.
    pub fill_rule: FillRule,
    /// Where pixels sample: their centres (default) or their corners (a half-pixel offset).
    pub pixel_centre: PixelCentre,
    /// The kernel specialized to the scene's plan (default), or the general model forced.
    pub plan: PlanChoice,
    /// Bands of scanlines rendered in parallel; 0 chooses from the bytes a band holds and the
    /// thread count (`render::BAND_BYTES`). The image is the same for every value.
    pub bands: u32,
    /// How triangles' rows get their values: from exact barycentric weights (default), or by
    /// the lecture's steps along the edges then across the span (see [`TriangleSetup`]).
    pub triangle_setup: TriangleSetup,
}

impl RenderOptions {
    /// The same options drawing by `conventions`' render-loop conventions (interpolation,
    /// flat rule and normal, clamp, fill rule, pixel centre).
    pub fn with_conventions(self, conventions: &Conventions) -> Self {
        RenderOptions {
            interpolation: conventions.interpolation,
            flat_rule: conventions.flat_rule,
            flat_normal: conventions.flat_normal,
            clamp: conventions.clamp,
            fill_rule: conventions.fill_rule,
            pixel_centre: conventions.pixel_centre,
            ..self
        }
    }

    pub fn new(model: ShadingModel) -> Self {
        RenderOptions {
            model,
            precision: Precision::F64,
            interpolation: Interpolation::ScreenLinear,
            cull_back_faces: false,
            flat_rule: FlatRule::Centre,
            flat_normal: FlatNormal::Face,
            clamp: Clamp::Export,
            fill_rule: FillRule::TopLeft,
            pixel_centre: PixelCentre::Half,
            plan: PlanChoice::Specialized,
            bands: 0,
            triangle_setup: TriangleSetup::default(),
        }
    }
}

/// A rendered frame: its output (a linear [`Framebuffer`], or with [`render_picture`] an
/// 8-bit [`Picture`]), what the render counted and how long it took.
#[derive(Clone, Debug)]
pub struct Render<O = Framebuffer> {
    pub framebuffer: O,
    pub counts: Counts,
    pub options: RenderOptions,
    /// Polygons split into triangles because they were not convex on screen.
    pub split_polygons: u64,
    /// Points where the lighting had no direction (a point light on the surface): ambient only.
    pub degenerate_points: u64,
    pub seconds: f64,
    /// What the scene's lighting needs (the kernel ran is [`Plan::specializable`] unless
    /// [`PlanChoice::Full`] was asked for).
    pub plan: Plan,
    /// Where the frame's time went.
    pub stages: Stages,
}

/// Seconds of a frame per stage (`shadelab bench --breakdown`), as wall-clock equivalents:
/// a stage run by every thread at once (the bands) counts its threads' time divided by the
/// threads. Clearing overlaps the geometry pass (and is done band by band for the band's
/// own buffers), so the stages may add up to more than the frame.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct Stages {
    /// Allocating or clearing the output (ids), and each band's depth (and picture ids).
    pub clear: f64,
    /// Projection, clipping, culling, the polygons' attributes, binning them to bands.
    pub geometry: f64,
    /// Edges and spans through the depth test into the model's sink.
    pub raster: f64,
    /// Lighting evaluations: before rasterizing (flat, Gouraud) and after (Phong).
    pub lighting: f64,
    /// Each band into the output: the background, for a picture encoding and quantizing.
    pub resolve: f64,
}

impl Stages {
    fn plus(self, o: Stages) -> Stages {
        Stages {
            clear: self.clear + o.clear,
            geometry: self.geometry + o.geometry,
            raster: self.raster + o.raster,
            lighting: self.lighting + o.lighting,
            resolve: self.resolve + o.resolve,
        }
    }

    fn divided(self, n: f64) -> Stages {
        Stages {
            clear: self.clear / n,
            geometry: self.geometry / n,
            raster: self.raster / n,
            lighting: self.lighting / n,
            resolve: self.resolve / n,
        }
    }
}

/// Renders the scene with the given model, precision and interpolation.
pub fn render(prepared: &Prepared, options: &RenderOptions) -> crate::Result<Render> {
    render_into(prepared, options, None)
}

/// [`render`] into a framebuffer from an earlier frame (its depth and ids cleared while the
/// geometry pass runs, every colour rewritten), as a real-time renderer reuses its buffers:
/// no fresh megabytes to fault in per frame. A framebuffer of another size is replaced. The image is the same.
pub fn render_into(
    prepared: &Prepared,
    options: &RenderOptions,
    reuse: Option<Framebuffer>,
) -> crate::Result<Render> {
    render_as(prepared, options, (), reuse)
}

/// [`render`] straight to 8-bit pixels encoded as `export` says: each band is quantized as
/// soon as it is drawn, so no linear colour buffer is kept (the same bytes as
/// `render(…).framebuffer.to_canvas_as(export)`, an eighth of the memory).
pub fn render_picture(
    prepared: &Prepared,
    options: &RenderOptions,
    export: Export,
) -> crate::Result<Render<Picture>> {
    render_as(prepared, options, export, None)
}

/// [`render`] into output `O` made with `settings`, reusing an earlier frame's output when
/// it has the size ([`render_into`], [`render_picture`]).
pub fn render_as<O: Output>(
    prepared: &Prepared,
    options: &RenderOptions,
    settings: O::Settings,
    reuse: Option<O>,
) -> crate::Result<Render<O>> {
    let start = Instant::now();
    let target = Target::new(prepared.width, prepared.height)?;
    let mut slot = Slot {
        reuse,
        made: None,
        target,
        background: prepared.background,
        settings,
        palette: O::Palette::default(),
    };
    let frame = Frame {
        prepared,
        options,
        plan: Plan::of(prepared),
        output: &mut slot,
    };
    // The shading model, chosen here once: its type carries it through the geometry pass,
    // the span sink and the lighting after rasterization.
    let drawn = match options.model {
        ShadingModel::Flat => in_precision(
            Flat {
                rule: options.flat_rule,
                normal: options.flat_normal,
                clamp: options.clamp,
            },
            frame,
        ),
        ShadingModel::Gouraud => in_precision(Gouraud { clamp: options.clamp }, frame),
        ShadingModel::Phong => in_precision(Phong::new(face_normals(prepared)), frame),
    }?;
    let framebuffer = slot
        .made
        .ok_or_else(|| crate::Error::input("render", "the frame's output was not made"))?;
    Ok(Render {
        framebuffer,
        counts: drawn.counts,
        options: *options,
        split_polygons: drawn.split_polygons,
        degenerate_points: drawn.degenerate_points,
        seconds: start.elapsed().as_secs_f64(),
        plan: drawn.plan,
        stages: drawn.stages,
    })
}

/// The frame's output as the passes see it, whatever its type: made (or a reused one made
/// ready) while the geometry pass runs, then cut into bands. A trait object, so that the
/// passes, compiled for each model, precision and kernel, are compiled once for every output.
trait FrameOutput: Send {
    fn make(&mut self) -> crate::Result<()>;
    /// The output in bands of `rows` rows, each resolving its covered pixels from
    /// `colours` by polygon id when given ([`Model::colours_by_polygon`]).
    fn bands<'a>(&'a mut self, rows: u32, colours: Option<&[Rgb<f64>]>) -> Vec<Band<'a>>;
}

/// An output of type `O` to make: from `reuse` if it fits, else allocated.
struct Slot<O: Output> {
    reuse: Option<O>,
    made: Option<O>,
    target: Target,
    background: Rgb<f64>,
    settings: O::Settings,
    /// The polygons' colours as the output stores them, when the bands resolve by id.
    palette: O::Palette,
}

impl<O: Output> FrameOutput for Slot<O> {
    fn make(&mut self) -> crate::Result<()> {
        let made = O::reuse_or_allocate(self.reuse.take(), self.target, self.background, self.settings)?;
        self.made = Some(made);
        Ok(())
    }

    fn bands<'a>(&'a mut self, rows: u32, colours: Option<&[Rgb<f64>]>) -> Vec<Band<'a>> {
        let Some(output) = self.made.as_mut() else {
            return Vec::new();
        };
        let palette = colours.map(|colours| {
            output.palette(colours, &mut self.palette);
            &self.palette
        });
        output.bands(rows, palette)
    }
}

/// One frame to draw: the scene, the options, the plan, the output.
struct Frame<'a> {
    prepared: &'a Prepared,
    options: &'a RenderOptions,
    plan: Plan,
    output: &'a mut dyn FrameOutput,
}

/// What the passes of a frame give besides the output.
struct Drawn {
    counts: Counts,
    split_polygons: u64,
    degenerate_points: u64,
    plan: Plan,
    stages: Stages,
}

/// Every polygon's face normal by id: Phong's fallback where normals cancel.
fn face_normals(prepared: &Prepared) -> Vec<Option<glam::DVec3>> {
    prepared
        .objects
        .iter()
        .flat_map(|o| o.face_normals.iter().copied())
        .collect()
}

/// The frame in model `M`, lit in the precision asked for.
fn in_precision<M: Model>(model: M, frame: Frame<'_>) -> crate::Result<Drawn> {
    match frame.options.precision {
        Precision::F32 => with_plan_kernel::<f32, M>(model, frame),
        Precision::F64 => with_plan_kernel::<f64, M>(model, frame),
    }
}

/// The frame in model `M` and precision `T`, lit by the kernel the plan calls for: [`draw`]
/// is compiled once per kernel (the general one and 32 specialized), so the per-pixel code
/// decides no term.
fn with_plan_kernel<T: Real, M: Model>(model: M, frame: Frame<'_>) -> crate::Result<Drawn> {
    let inputs = kernel_inputs(frame.prepared);
    let choice = frame.plan.kernel(frame.options.plan);
    with_kernel!(T, &inputs, choice, |kernel| draw::<T, M, _>(
        &model, kernel, frame
    ))
}

/// The passes of one frame in model `M`, precision `T`, kernel `K`.
fn draw<T: Real, M: Model, K: Kernel<T>>(model: &M, kernel: &K, frame: Frame<'_>) -> crate::Result<Drawn> {
    let (prepared, options, output) = (frame.prepared, frame.options, frame.output);
    let target = Target::new(prepared.width, prepared.height)?;
    let rows = band::band_rows(target, options.bands, <M::Record<T> as Record>::BYTES_PER_PIXEL);
    let banding = Banding::new(rows, target.height());
    // 1. Geometry (compute-bound) while the output is allocated or a reused one's ids are
    // cleared (memory-bound): the two overlap.
    let (geometry, made) = rayon::join(
        || {
            let rules = ScreenRules {
                cull_back_faces: options.cull_back_faces,
                pixel_centre: options.pixel_centre,
            };
            geometry_pass::<T, M, K>(model, kernel, prepared, (rules, banding))
        },
        || {
            let start = Instant::now();
            let made = output.make();
            (made, start.elapsed().as_secs_f64())
        },
    );
    let GeometryPass {
        chunks,
        colours,
        evaluations: before,
        mut stages,
    } = geometry?;
    let (made, clear) = made;
    made?;
    stages.clear = clear;
    // 2. Bands of rows, in parallel: the polygons binned to each band, rasterized through the
    // model's sink, finished by the model (Phong lights each visible pixel), resolved into
    // the output.
    let rasterizer = Rasterizer::new(target, options.interpolation)
        .with_fill_rule(options.fill_rule)
        .with_triangle_setup(options.triangle_setup);
    let results: Vec<crate::Result<BandCounts>> = output
        .bands(rows, colours.as_deref())
        .into_par_iter()
        .enumerate()
        .map(|(i, b)| {
            let place = (i, rows);
            band::draw::<T, M, K>(model, kernel, &chunks, rasterizer.clone(), place, b)
        })
        .collect();
    let mut counts = Counts {
        polygons: chunks.iter().map(|g| g.drawn).sum(),
        ..Counts::default()
    };
    let mut evaluations = before;
    let mut band_stages = Stages::default();
    for r in results {
        let r = r?;
        counts.fragments += r.fragments;
        counts.pixels += r.covered;
        evaluations = evaluations.plus(r.evaluations);
        band_stages = band_stages.plus(r.stages);
    }
    let stages = stages.plus(band_stages.divided(rayon::current_num_threads() as f64));
    counts.evaluations = evaluations.count;
    Ok(Drawn {
        counts,
        split_polygons: chunks.iter().map(|g| g.split).sum(),
        degenerate_points: evaluations.degenerate,
        plan: frame.plan,
        stages,
    })
}

/// What the geometry pass gives: its chunks, the polygons' colours by id when the model
/// paints a polygon in one colour ([`Model::colours_by_polygon`]), its lighting evaluations
/// and its stage times.
struct GeometryPass<P> {
    chunks: Vec<Geometry<P>>,
    colours: Option<Vec<Rgb<f64>>>,
    evaluations: Evaluations,
    stages: Stages,
}

/// The geometry of every object, object after object, polygons in order: the model lights
/// what it lights before rasterizing (flat: each visible polygon; Gouraud: each vertex of
/// one; Phong: nothing), then the visible polygons go to the screen with the model's
/// attributes and paint.
fn geometry_pass<T: Real, M: Model, K: Kernel<T>>(
    model: &M,
    kernel: &K,
    prepared: &Prepared,
    (rules, banding): (ScreenRules, Banding),
) -> crate::Result<GeometryPass<M::Paint>> {
    let start = Instant::now();
    let mut lighting = 0.0;
    let mut chunks = Vec::new();
    let mut evaluations = Evaluations::default();
    let mut colours: Option<Vec<Rgb<f64>>> = None;
    let mut first_id = 0u32;
    for (index, o) in prepared.objects.iter().enumerate() {
        let normals = o
            .mesh
            .normals()
            .ok_or_else(|| crate::Error::input("mesh", "a prepared mesh has vertex normals"))?;
        let object = Object {
            index,
            mesh: &o.mesh,
            normals,
            face_normals: &o.face_normals,
            centres: &o.centres,
        };
        let projected = geometry::project(prepared, &object, rules)?;
        let lit_at = Instant::now();
        let (lit, e) = model.light::<T, K>(kernel, &object, &projected.visible);
        lighting += lit_at.elapsed().as_secs_f64();
        evaluations = evaluations.plus(e);
        chunks.extend(geometry::polygons(
            model,
            &object,
            &lit,
            &projected,
            first_id,
            (rules, banding),
        ));
        // ids run on from object to object, and so do the colours
        if let Some(lit) = M::colours_by_polygon(lit) {
            match &mut colours {
                Some(all) => all.extend(lit),
                None => colours = Some(lit),
            }
        }
        first_id += o.mesh.polygon_count() as u32;
    }
    let stages = Stages {
        geometry: start.elapsed().as_secs_f64() - lighting,
        lighting,
        ..Stages::default()
    };
    Ok(GeometryPass {
        chunks,
        colours,
        evaluations,
        stages,
    })
}
