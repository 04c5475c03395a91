//! Analyses of rendered images: the artefacts the lecture names for each shading model.
//!
//! In: framebuffers (colours and the rasterizer's polygon-id edge map) and the prepared
//! meshes they came from. Out: measurements as named structs: [`mach_bands`] (C0 / C1 breaks
//! at polygon edges and the centre–surround prediction of the bands a viewer sees),
//! [`highlights`] (Gouraud's missed and oversized highlights against Phong and the analytic
//! reference), [`t_junctions`] (the shading seam across a T-vertex's edge), [`perception`]
//! (the difference-of-Gaussians model of Mach bands), [`normals`] (averaged normals far from
//! every adjacent face, and the crease fix).
//!
//! [`study`] puts them to work: each study renders what its measurement needs, applies the
//! fix, renders again and decides, returning plain structs that `shadelab analyze` prints
//! and the handbook pictures. The measurements themselves never render: they only read what
//! they are given. Mesh-level operations (T-junction detection, the subdivision and
//! ghost-vertex fixes) live in [`crate::mesh`].

pub mod highlights;
pub mod mach_bands;
pub mod normals;
pub mod perception;
pub mod study;
pub mod t_junctions;

use crate::math::Rgb;

/// Rec. 709 luminance weights of linear RGB.
pub const LUMINANCE_WEIGHTS: [f64; 3] = [0.2126, 0.7152, 0.0722];

/// The luminance `Y = 0.2126 R + 0.7152 G + 0.0722 B` of a linear colour.
pub fn luminance(c: Rgb<f64>) -> f64 {
    let [r, g, b] = LUMINANCE_WEIGHTS;
    r * c.r + g * c.g + b * c.b
}

/// The median of the finite values (`0` for none).
pub(crate) fn median(values: impl Iterator<Item = f64>) -> f64 {
    let finite: Vec<f64> = values.filter(|x| x.is_finite()).collect();
    crate::math::median(&finite).unwrap_or(0.0)
}
