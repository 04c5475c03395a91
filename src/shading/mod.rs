//! Shading: the lecture's three models, each a type that carries out its whole part of a draw.
//!
//! In: a lighting [`Kernel`] (the Phong sum at a point, [`kernel`]), the objects' meshes one
//! at a time, the rasterizer's spans of one band of rows at a time. Out: the band's colours
//! (and depths and polygon ids), and the lighting [`Evaluations`] made. `render` picks the
//! model once ([`Flat`], [`Gouraud`] or [`Phong`], by [`ShadingModel`]) and calls the steps
//! of [`Model`] in order; nothing below compares a model again.
//!
//! The three models side by side (the rows are [`Model`]'s steps):
//!
//! | step | [`Flat`] | [`Gouraud`] | [`Phong`] |
//! |---|---|---|---|
//! | 1. [`Model::light`]: lit before rasterizing | each visible polygon once, at its centre with its face normal (or GL's provoking vertex, [`FlatRule`]) | each vertex of a visible polygon once | nothing |
//! | 2. [`Model::polygon`]: carried per vertex ([`Model::ATTRIBUTES`]) and per polygon ([`Model::Paint`]) | nothing (its colour goes to the output by polygon id, [`Model::colours_by_polygon`]) | the vertex colours (3) | normal and position (6); the object |
//! | 3. [`Model::span`]: the span sink writes, per pixel passing the depth test | nothing but depth and id (the resolve gives the pixel its polygon's colour) | the colour interpolated along the edges, then across the span | the interpolated normal and position ([`Model::Record`]) |
//! | 4. [`Model::finish`]: lit after rasterizing a band | nothing | nothing | each visible pixel once, its normal renormalized |
//! | evaluations ([`ShadingModel::evaluated_per`]) | per polygon | per vertex | per pixel |
//!
//! The pieces: [`kernel`] (the general and the specialized lighting kernels), [`lanes`]
//! (eight points side by side, the kernels' vectorized form), [`points`] (flat's and
//! Gouraud's lighting at points, eight at a time), [`sink`] (a band's buffers, the span walk
//! by forward differences, the sink handing spans to a model), and one file per model.

mod flat;
mod gouraud;
pub mod kernel;
pub mod lanes;
mod phong;
pub mod points;
pub mod sink;

pub use flat::Flat;
pub use gouraud::Gouraud;
pub use kernel::{
    Full, Kernel, KernelChoice, KernelInputs, KernelUser, Needs, Specialized, lit, run_with_kernel,
};
pub use lanes::{Colours, LANES, Lanes};
pub use phong::{Phong, Surfaces};
pub use sink::{BandBuffers, Record, Sink, SpanPixels, Touched};

use crate::math::{Real, Rgb};
use crate::mesh::Mesh;
use crate::raster::Span;
use glam::DVec3;
use serde::Serialize;

#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, PartialOrd, Ord)]
#[serde(rename_all = "lowercase")]
pub enum ShadingModel {
    Flat,
    Gouraud,
    Phong,
}

impl ShadingModel {
    pub const ALL: [ShadingModel; 3] = [ShadingModel::Flat, ShadingModel::Gouraud, ShadingModel::Phong];

    pub fn name(self) -> &'static str {
        match self {
            ShadingModel::Flat => "flat",
            ShadingModel::Gouraud => "gouraud",
            ShadingModel::Phong => "phong",
        }
    }

    /// The lecture's title for the model.
    pub fn title(self) -> &'static str {
        match self {
            ShadingModel::Flat => "Flat",
            ShadingModel::Gouraud => "Gouraud",
            ShadingModel::Phong => "Phong",
        }
    }

    /// What one lighting evaluation is made for.
    pub fn evaluated_per(self) -> &'static str {
        match self {
            ShadingModel::Flat => "polygon",
            ShadingModel::Gouraud => "vertex",
            ShadingModel::Phong => "pixel",
        }
    }
}

/// Where colours are clamped to [0, 1].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Clamp {
    /// The lecture's: colours stay unclamped until the image is written (Gouraud
    /// interpolates the vertex colours as lit, above 1 where a highlight is).
    #[default]
    Export,
    /// OpenGL's fixed-function pipeline: each vertex colour is clamped before it is
    /// interpolated (Gouraud), and flat's one colour too.
    Vertex,
}

impl Clamp {
    /// The colours a model lit before rasterizing (flat's polygons, Gouraud's vertices) as
    /// this rule leaves them: unchanged, or each channel clamped to [0, 1].
    pub fn apply(self, colours: &mut [Rgb<f64>]) {
        if self == Clamp::Vertex {
            for c in colours {
                *c = Rgb::new(c.r.clamp(0.0, 1.0), c.g.clamp(0.0, 1.0), c.b.clamp(0.0, 1.0));
            }
        }
    }
}

/// Which normal flat shading lights a polygon with.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum FlatNormal {
    /// The polygon's face normal (the lecture's; also what the peers' de-indexed GL meshes
    /// carry at every corner).
    #[default]
    Face,
    /// The provoking (last) vertex's own normal: plain `GL_FLAT` on a smooth mesh.
    Provoking,
}

/// Where flat shading evaluates the lighting.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum FlatRule {
    /// The lecture's: at the polygon's centre with the face normal.
    #[default]
    Centre,
    /// OpenGL's: at the polygon's last (provoking) vertex, lit with the [`FlatNormal`] asked
    /// for (`render --provoking-vertex` alone uses the vertex's own normal, as `GL_FLAT` does).
    ProvokingVertex,
}

/// What a render did.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize)]
pub struct Counts {
    /// Lighting evaluations: per polygon (flat), per vertex (Gouraud), per pixel (Phong).
    pub evaluations: u64,
    /// Polygons handed to the rasterizer (after near-plane clipping and culling).
    pub polygons: u64,
    /// Pixels covered in the final image.
    pub pixels: u64,
    /// Fragments that passed the depth test (pixels drawn, overdraw included).
    pub fragments: u64,
}

/// Lighting evaluations made, and how many of them had no direction (a point light on the
/// surface: ambient only).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Evaluations {
    pub count: u64,
    pub degenerate: u64,
}

impl Evaluations {
    /// One more evaluation, degenerate or not.
    pub fn add(&mut self, degenerate: bool) {
        self.count += 1;
        self.degenerate += u64::from(degenerate);
    }

    pub fn plus(self, other: Evaluations) -> Evaluations {
        Evaluations {
            count: self.count + other.count,
            degenerate: self.degenerate + other.degenerate,
        }
    }
}

/// One object as the models see it: its index (its material in the kernel), its world-space
/// mesh with a vertex normal per vertex, and its face normals (`None` for a zero-area polygon).
#[derive(Clone, Copy, Debug)]
pub struct Object<'a> {
    pub index: usize,
    pub mesh: &'a Mesh,
    pub normals: &'a [DVec3],
    pub face_normals: &'a [Option<DVec3>],
    /// Per polygon, its centre ([`crate::mesh::Mesh::polygon_centre`]).
    pub centres: &'a [DVec3],
}

/// One shading model's part in a draw, in the order the draw calls the steps (the table in
/// the module's header shows the three side by side).
pub trait Model: Sync {
    /// Attributes per vertex the rasterizer interpolates.
    const ATTRIBUTES: usize;
    /// What a polygon is painted with.
    type Paint: Copy + Default + Send + Sync;
    /// An object's lighting before rasterization.
    type Lit: Send + Sync;
    /// What the sink records per pixel of a band for [`Model::finish`].
    type Record<T: Real>: Record;

    /// 1. Lights, before rasterizing, the points of `object`'s visible polygons the model
    ///    lights then.
    fn light<T: Real, K: Kernel<T>>(
        &self,
        kernel: &K,
        object: &Object<'_>,
        visible: &[bool],
    ) -> (Self::Lit, Evaluations);

    /// 2. A visible polygon: its corners' attributes ([`Model::ATTRIBUTES`] each, corner after
    ///    corner) appended to `attributes`, and its paint.
    fn polygon(
        &self,
        object: &Object<'_>,
        lit: &Self::Lit,
        polygon: usize,
        attributes: &mut Vec<f64>,
    ) -> Self::Paint;

    /// 3. The span sink: the pixels of `span` nearer than the depth stored get their depth,
    ///    the span's polygon id and the model's colour or record (flat: neither, its colour
    ///    is its polygon's, [`Model::colours_by_polygon`]); returns how many.
    fn span<T: Real>(
        &self,
        paint: Self::Paint,
        span: &Span<'_>,
        pixels: SpanPixels<'_>,
        record: &mut Self::Record<T>,
    ) -> u64;

    /// After the geometry pass, an object's lighting as the one colour each of its polygons
    /// paints every pixel it covers, when the model paints so (flat): its spans then write
    /// only depth and id, and the resolve gives each covered pixel its polygon's colour
    /// (`render::output`: for an 8-bit picture, the polygon's colour quantized once).
    /// `None` (Gouraud, Phong): the spans and [`Model::finish`] write the colours.
    fn colours_by_polygon(_lit: Self::Lit) -> Option<Vec<Rgb<f64>>> {
        None
    }

    /// 4. After a band is rasterized: the lighting left until every polygon is drawn.
    fn finish<T: Real, K: Kernel<T>>(
        &self,
        kernel: &K,
        record: &Self::Record<T>,
        band: &mut BandBuffers<'_>,
    ) -> Evaluations;
}
