//! Rendering a scene: the orchestration around the shading stage. Preparation (meshes,
//! normals, camera), the render plan (what the scene's lighting needs per pixel, hence which
//! lighting kernel runs), the render loop (the model and kernel chosen once; projection,
//! clipping and culling; parallel bands of scanlines through the model's span sink), the
//! ray-cast reference and the `Flat | Gouraud | Phong` comparison figure.
//!
//! In: a [`Scene`](crate::scene::Scene). Out: [`Render`]s (framebuffer + counts) and PNGs.
//!
//! Inside, dependencies run one way: `prepare ← plan ← draw`, `geometry ← band ← draw`,
//! `draw ← compare`, `prepare, plan ← reference`. The shading itself (sinks, per-model
//! lighting, kernels) is [`crate::shading`]'s.

mod band;
mod bins;
mod compare;
mod draw;
mod geometry;
mod output;
mod plan;
mod prepare;
pub mod probe;
mod reference;

/// The kernels' old home: they are [`crate::shading`]'s now.
pub use crate::shading::{Colours, Full, Kernel, KernelUser, LANES, Lanes, lit};
pub use band::{BAND_BYTES, BAND_PIXELS};
pub use compare::{compare, comparison_figure};
pub use draw::{Precision, Render, RenderOptions, Stages, render, render_as, render_into, render_picture};
pub use output::{Output, estimated_bytes};
pub use plan::{Plan, PlanChoice, kernel_inputs, viewer, with_kernel};
pub use prepare::{MeshFiles, Prepared, PreparedObject, WELD_TOLERANCE, prepare, prepare_with, primitive};
pub use reference::{ReferenceHit, reference, surface_at};
