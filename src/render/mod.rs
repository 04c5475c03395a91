//! Rendering a scene: preparation (meshes, normals, camera), the render loop through the
//! rasterizer and a shading model, and the `Flat | Gouraud | Phong` comparison figure.
//!
//! In: a [`Scene`](crate::scene::Scene). Out: [`Render`]s (framebuffer + counts) and PNGs.

mod compare;
mod draw;
mod prepare;
mod reference;

pub use compare::{compare, comparison_figure};
pub use draw::{Precision, Render, RenderOptions, render};
pub use prepare::{Prepared, PreparedObject, WELD_TOLERANCE, prepare, primitive};
pub use reference::reference;
