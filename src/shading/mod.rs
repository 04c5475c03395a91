//! The lecture's three shading models: what each lights, and how often.
//!
//! In: nothing but the choice. Out: [`ShadingModel`], [`FlatRule`] and the [`Counts`] a render
//! reports. The models are carried out by the render loop: `render::geometry` lights flat
//! polygons and Gouraud vertices, and `render::band`'s span sink writes the constant or
//! interpolated colour, or (Phong) records the interpolated normal and position per pixel and
//! lights each visible pixel once.
//!
//! - **Flat**: one lighting evaluation per polygon, at its centre (the vertex average) with
//!   the face normal; GL's provoking-vertex rule (the last vertex, lit with its normal) as an
//!   option ([`FlatRule`]). Every pixel of the polygon gets that colour.
//! - **Gouraud**: one evaluation per vertex (each mesh vertex once, however many polygons
//!   share it); the colours are interpolated along the edges, then across each scanline.
//! - **Phong**: normals and positions are interpolated; after all polygons are drawn, each
//!   visible pixel's normal is renormalized and lit: one evaluation per covered pixel.
//!
//! Each model's count of lighting evaluations is reported in [`Counts`].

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
