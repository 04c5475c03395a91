//! The render loop: the scene's [`Plan`] picks a lighting kernel once; the geometry pass
//! (`geometry.rs`) projects, clips and culls every polygon (and lights them for flat and
//! Gouraud) in parallel; then bands of scanlines (`band.rs`) rasterize in parallel, each
//! through the depth test and, for Phong, one lighting evaluation per visible pixel.
//!
//! In: a [`Prepared`] scene and [`RenderOptions`] (model, precision, culling, plan choice,
//! bands, and the conventions: interpolation, flat rule and normal, clamp, fill rule, pixel
//! centre; see `docs/conventions.md`). Out: a [`Render`]: the framebuffer, the
//! evaluation counts, the time.
//!
//! Lighting and the interpolation of attributes along spans run in the precision asked for
//! (f64 the reference, f32 the fast path); geometry, clipping, edge interpolation and depth
//! run in f64. The image does not depend on the number of bands or threads.

use super::band::{BandBuffers, BandCounts, band};
use super::geometry::{self, Geometry};
use super::kernel::{Kernel, KernelUser, with_kernel};
use super::plan::{Plan, PlanChoice};
use super::prepare::Prepared;
use crate::conventions::Conventions;
use crate::framebuffer::Framebuffer;
use crate::math::Real;
use crate::raster::{FillRule, Interpolation, PixelCentre, Target};
use crate::shading::{Clamp, Counts, FlatNormal, FlatRule, ShadingModel};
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
    /// Bands of scanlines rendered in parallel; 0 chooses from the thread count. The image is
    /// the same for every value.
    pub bands: u32,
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
        }
    }
}

#[derive(Clone, Debug)]
pub struct Render {
    pub framebuffer: Framebuffer,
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
    let start = Instant::now();
    let plan = Plan::of(prepared);
    let full = options.plan == PlanChoice::Full;
    let draw = Draw {
        prepared,
        options,
        plan,
        start,
        reuse,
    };
    match options.precision {
        Precision::F32 => with_kernel::<f32, _>(prepared, &plan, full, draw),
        Precision::F64 => with_kernel::<f64, _>(prepared, &plan, full, draw),
    }
}

struct Draw<'a> {
    prepared: &'a Prepared,
    options: &'a RenderOptions,
    plan: Plan,
    start: Instant,
    reuse: Option<Framebuffer>,
}

impl<T: Real> KernelUser<T> for Draw<'_> {
    type Output = crate::Result<Render>;

    fn run<K: Kernel<T>>(self, kernel: &K) -> crate::Result<Render> {
        let (prepared, options) = (self.prepared, self.options);
        let target = Target::new(prepared.width, prepared.height)?;
        let mut counts = Counts::default();
        let (mut split_polygons, mut degenerate_points) = (0, 0);
        // 1. Geometry (compute-bound) while a reused framebuffer's depth and ids are cleared
        // (memory-bound): the two overlap.
        let (geometry, mut fb) = rayon::join(
            || geometry_of::<T, K>(prepared, options, kernel),
            || match self.reuse {
                Some(mut fb) if fb.target == target => {
                    // Depth and ids only: each band paints the background into the pixels
                    // nothing covered (`band::finish`), so no colour is written twice.
                    fb.background = prepared.background;
                    fb.depth.clear();
                    fb.polygons.clear();
                    fb
                }
                _ => Framebuffer::new(target, prepared.background),
            },
        );
        let (chunks, lit) = geometry?;
        counts.evaluations += lit.evaluations;
        degenerate_points += lit.degenerate;
        for g in &chunks {
            counts.polygons += g.drawn;
            split_polygons += g.split;
        }
        // 2. Bands of rows, in parallel.
        let background = prepared.background;
        let rows = band_rows(target, options.bands);
        let pixels = rows as usize * target.width() as usize;
        let phong = options.model == ShadingModel::Phong;
        // Every polygon's face normal by id: Phong's fallback where normals cancel.
        let face_normals: Vec<_> = match phong {
            true => prepared
                .objects
                .iter()
                .flat_map(|o| o.face_normals.iter().copied())
                .collect(),
            false => Vec::new(),
        };
        let bands: Vec<BandBuffers<'_>> = fb
            .colour
            .chunks_mut(pixels)
            .zip(fb.depth.as_mut_slice().chunks_mut(pixels))
            .zip(fb.polygons.as_mut_slice().chunks_mut(pixels))
            .enumerate()
            .map(|(b, ((colour, depth), ids))| {
                let y0 = b as u32 * rows;
                BandBuffers {
                    y0,
                    y1: (y0 + rows).min(target.height()),
                    colour,
                    depth,
                    ids,
                }
            })
            .collect();
        let results: Vec<crate::Result<BandCounts>> = bands
            .into_par_iter()
            .map(|b| {
                band::<T, K>(
                    kernel,
                    &chunks,
                    &face_normals,
                    target,
                    options.interpolation,
                    options.fill_rule,
                    phong,
                    background,
                    b,
                )
            })
            .collect();
        for r in results {
            let r = r?;
            counts.fragments += r.fragments;
            counts.evaluations += r.evaluations;
            counts.pixels += r.covered;
            degenerate_points += r.degenerate;
        }
        Ok(Render {
            counts,
            split_polygons,
            degenerate_points,
            framebuffer: fb,
            options: *options,
            seconds: self.start.elapsed().as_secs_f64(),
            plan: self.plan,
        })
    }
}

/// The geometry of every object, object after object, polygons in order, with the lighting
/// counts of flat and Gouraud.
fn geometry_of<T: Real, K: Kernel<T>>(
    prepared: &Prepared,
    options: &RenderOptions,
    kernel: &K,
) -> crate::Result<(Vec<Geometry>, geometry::Lit)> {
    let mut chunks: Vec<Geometry> = Vec::new();
    let mut lit = geometry::Lit::default();
    let mut first_id = 0u32;
    for index in 0..prepared.objects.len() {
        let (g, l) = geometry::object::<T, K>(prepared, options, kernel, index, first_id)?;
        lit.evaluations += l.evaluations;
        lit.degenerate += l.degenerate;
        chunks.extend(g);
        first_id += prepared.objects[index].mesh.polygon_count() as u32;
    }
    Ok((chunks, lit))
}

/// Rows per band: `height / bands` rounded up, with 4 bands per thread when not given.
fn band_rows(target: Target, bands: u32) -> u32 {
    let bands = if bands == 0 {
        4 * rayon::current_num_threads() as u32
    } else {
        bands
    };
    target.height().div_ceil(bands.clamp(1, target.height()))
}
