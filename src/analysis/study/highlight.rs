//! The highlight study: the scene made specular-only (`k_a = k_d = 0`), rendered in Gouraud,
//! Phong and the reference, and the highlights compared: Gouraud's misses and oversize areas.

use super::draw;
use crate::analysis::highlights::{HighlightReport, ObjectIds, highlights, reference_image, specular_only};
use crate::error::Result;
use crate::framebuffer::Framebuffer;
use crate::render::Prepared;
use crate::shading::ShadingModel;

/// The three specular-only renders and what they show.
#[derive(Clone, Debug)]
pub struct HighlightStudy {
    pub gouraud: Framebuffer,
    pub phong: Framebuffer,
    /// The reference's polygon buffer holds object indices.
    pub reference: Framebuffer,
    /// What the reference is: the analytic one, or perspective-correct Phong (said why).
    pub reference_source: &'static str,
    pub report: HighlightReport,
}

/// The highlights of `prepared`'s specular-only copy in Gouraud, Phong and the reference.
pub fn highlight_study(prepared: &Prepared) -> Result<HighlightStudy> {
    let specular = specular_only(prepared)?;
    let gouraud = draw(&specular, ShadingModel::Gouraud)?;
    let phong = draw(&specular, ShadingModel::Phong)?;
    let (reference, reference_source) = reference_image(&specular)?;
    let report = highlights(&gouraud, &phong, &reference, &ObjectIds::of_prepared(&specular))?;
    Ok(HighlightStudy {
        gouraud,
        phong,
        reference,
        reference_source,
        report,
    })
}
