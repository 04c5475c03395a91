//! The crease study: the averaged vertex normals that represent none of their faces (the
//! lecture's corrugated figure), the crease-angle fix ("test angle and threshold to defeat
//! averaging"), and Gouraud renders with the normals before and after.

use super::draw;
use crate::analysis::normals::{NormalsReport, crease_fix, creased};
use crate::error::Result;
use crate::framebuffer::Framebuffer;
use crate::mesh::NormalWeighting;
use crate::render::{Prepared, viewer};
use crate::shading::ShadingModel;

/// Each object's normals before and after the fix, and the two Gouraud renders.
#[derive(Clone, Debug)]
pub struct CreaseStudy {
    /// One report per object, in the scene's order.
    pub objects: Vec<NormalsReport>,
    /// The scene with every object's normals recomputed with the crease angle.
    pub creased: Prepared,
    /// Gouraud with the normals as prepared (averaged).
    pub averaged_render: Framebuffer,
    /// Gouraud with the creased normals.
    pub creased_render: Framebuffer,
}

/// The normals of `prepared`'s objects checked, creased (uniform weights, the lecture's
/// normalized sum) and checked again, with the lighting, materials and viewer of the scene.
pub fn crease_study(prepared: &Prepared) -> Result<CreaseStudy> {
    let viewer = viewer::<f64>(prepared);
    let mut fixed = prepared.clone();
    let mut objects = Vec::with_capacity(prepared.objects.len());
    for (o, f) in prepared.objects.iter().zip(&mut fixed.objects) {
        let weighting = NormalWeighting::Uniform;
        objects.push(crease_fix(
            &o.mesh,
            weighting,
            &prepared.lighting,
            &o.material,
            &viewer,
        )?);
        f.mesh = creased(&o.mesh, weighting)?;
    }
    Ok(CreaseStudy {
        objects,
        averaged_render: draw(prepared, ShadingModel::Gouraud)?,
        creased_render: draw(&fixed, ShadingModel::Gouraud)?,
        creased: fixed,
    })
}
