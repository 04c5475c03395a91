//! Rendering a scene: preparation (meshes, normals, camera), the render plan (what the
//! scene's lighting needs per pixel), the render loop through the rasterizer and a shading
//! model (in parallel bands), and the `Flat | Gouraud | Phong` comparison figure.
//!
//! In: a [`Scene`](crate::scene::Scene). Out: [`Render`]s (framebuffer + counts) and PNGs.

mod band;
mod compare;
mod draw;
mod geometry;
mod kernel;
mod plan;
mod prepare;
pub mod probe;
mod reference;

pub use compare::{compare, comparison_figure};
pub use draw::{Precision, Render, RenderOptions, render, render_into};
pub use kernel::{Full, Kernel, KernelUser, LANES, Lanes, viewer, with_kernel};
pub use plan::{Plan, PlanChoice};
pub use prepare::{MeshFiles, Prepared, PreparedObject, WELD_TOLERANCE, prepare, prepare_with, primitive};
pub use reference::{ReferenceHit, reference, surface_at};
