//! The flag values clap parses for the library's choices, once for every subcommand: each
//! mirror enum names its values as they are typed (`--model gouraud`, `--fix ghost`) and
//! turns into the library's type by `From` (`ShadingModel::from(ModelArg::Gouraud)`).

use clap::ValueEnum;
use shadelab::analysis::study::TJunctionFix;
use shadelab::raster::{Interpolation, TriangleSetup};
use shadelab::render::Precision;
use shadelab::shading::ShadingModel;

/// `--model`: the lecture's three shading models.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum ModelArg {
    /// One lighting evaluation per polygon, at its centre with the face normal.
    Flat,
    /// One per vertex; the colours interpolated along the edges and across each scanline.
    Gouraud,
    /// Normals and positions interpolated; one evaluation per covered pixel.
    Phong,
}

impl From<ModelArg> for ShadingModel {
    fn from(model: ModelArg) -> Self {
        match model {
            ModelArg::Flat => ShadingModel::Flat,
            ModelArg::Gouraud => ShadingModel::Gouraud,
            ModelArg::Phong => ShadingModel::Phong,
        }
    }
}

/// `--precision`: the arithmetic of the lighting.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum PrecisionArg {
    /// Single precision, the fast path.
    F32,
    /// Double precision, the reference.
    F64,
}

impl From<PrecisionArg> for Precision {
    fn from(precision: PrecisionArg) -> Self {
        match precision {
            PrecisionArg::F32 => Precision::F32,
            PrecisionArg::F64 => Precision::F64,
        }
    }
}

/// `--interpolation`: how attributes vary across a polygon on screen.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum InterpolationArg {
    /// Screen-linear, the lecture's.
    Linear,
    /// Perspective-correct.
    Perspective,
}

impl From<InterpolationArg> for Interpolation {
    fn from(interpolation: InterpolationArg) -> Self {
        match interpolation {
            InterpolationArg::Linear => Interpolation::ScreenLinear,
            InterpolationArg::Perspective => Interpolation::PerspectiveCorrect,
        }
    }
}

/// `--triangles`: how the rasterizer sets up a triangle's rows.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum TrianglesArg {
    /// From the exact barycentric weights of each row's first pixel centre (the default; no division a row).
    Barycentric,
    /// The lecture's steps: along the left and right edges, then across the span (four divisions a row).
    Edges,
}

impl From<TrianglesArg> for TriangleSetup {
    fn from(setup: TrianglesArg) -> Self {
        match setup {
            TrianglesArg::Barycentric => TriangleSetup::Barycentric,
            TrianglesArg::Edges => TriangleSetup::Edges,
        }
    }
}

/// `--fix`: the lecture's two solutions to a T-vertex.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum FixArg {
    /// Solution 1: subdivide so that polygons share all their vertices.
    Subdivide,
    /// Solution 2: a ghost vertex sharing C's values in the neighbouring polygon.
    Ghost,
}

impl From<FixArg> for TJunctionFix {
    fn from(fix: FixArg) -> Self {
        match fix {
            FixArg::Subdivide => TJunctionFix::Subdivide,
            FixArg::Ghost => TJunctionFix::GhostVertex,
        }
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum WeightingArg {
    /// The lecture's normalized sum: every face counts once.
    Uniform,
    /// Faces weighted by their area (the peers' GL meshes).
    Area,
    /// Faces weighted by their angle at the vertex.
    Angle,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum SpecularArg {
    /// (V·R)^n, the lecture's.
    Phong,
    /// (N·H)^n, OpenGL's fixed function.
    Blinn,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum FlatNormalArg {
    /// The face normal.
    Face,
    /// The provoking (last) vertex's normal.
    Provoking,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum ClampArg {
    /// Only when the image is written (the lecture's).
    Export,
    /// Each vertex colour before interpolation (OpenGL's Gouraud).
    Vertex,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum FillRuleArg {
    /// Top and left edges own their centres (the image's top-left rule).
    TopLeft,
    /// GL's: the top-left rule in GL's window coordinates (bottom and left edges in the image).
    Gl,
}
