//! Studies: an artefact measured end to end, as the CLI (`shadelab analyze`) and the handbook
//! (`docs/artifacts.md`) both show it. Unlike the measurements beside it, a study renders:
//! it draws the scene in the models it needs (through [`crate::render`]), applies a fix where
//! there is one, renders again, measures before and after, and decides.
//!
//! In: a prepared scene (and the choices: models, fixes). Out: plain result structs holding
//! the renders and the measurements, for a caller to print or picture.
//! - [`mach_band_study`]: each model's render, its [`MachBandReport`](super::mach_bands::MachBandReport) and the scanline to plot.
//! - [`highlight_study`]: the specular-only scene in Gouraud, Phong and the reference, and the
//!   [`HighlightReport`](super::highlights::HighlightReport) of misses and oversize highlights.
//! - [`t_junction_study`]: every T-junction, the Gouraud seam across its edge before and after
//!   each fix (subdivision, ghost vertex), and whether the fixes closed every seam.
//! - [`crease_study`]: the unrepresentative averaged normals of each object, the crease-angle
//!   fix, and Gouraud renders with both sets of normals.

mod crease;
mod highlight;
mod mach_band;
mod t_junction;

pub use crease::{CreaseStudy, crease_study};
pub use highlight::{HighlightStudy, highlight_study};
pub use mach_band::{MachBandStudy, mach_band_study};
pub use t_junction::{FixedRender, JunctionSeams, TJunctionFix, TJunctionStudy, t_junction_study};

use crate::error::Result;
use crate::framebuffer::Framebuffer;
use crate::render::{Prepared, RenderOptions, render};
use crate::shading::ShadingModel;

/// The scene rendered in `model` with the default options (f64, screen-linear).
fn draw(prepared: &Prepared, model: ShadingModel) -> Result<Framebuffer> {
    Ok(render(prepared, &RenderOptions::new(model))?.framebuffer)
}
