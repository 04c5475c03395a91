//! The T-junction study: find every T-vertex, fix the meshes by the lecture's two solutions
//! (subdivision, the ghost vertex), render Gouraud before and after, measure the seam across
//! each junction's edge in every render, and decide whether the fixes closed the seams.

use super::draw;
use crate::analysis::t_junctions::{SEAM_TOLERANCE, Seam, seam, with_fixed_meshes};
use crate::error::Result;
use crate::framebuffer::Framebuffer;
use crate::mesh::{Mesh, T_JUNCTION_TOLERANCE, TJunction};
use crate::projection::{Projector, Viewport};
use crate::render::Prepared;
use crate::shading::ShadingModel;
use serde::Serialize;

/// The lecture's two solutions to a T-vertex.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum TJunctionFix {
    /// Solution 1: subdivide the polygon so that polygons share all their vertices.
    Subdivide,
    /// Solution 2: a ghost vertex at C in the polygon whose edge C lies in, carrying C's values.
    GhostVertex,
}

impl TJunctionFix {
    pub const BOTH: [TJunctionFix; 2] = [TJunctionFix::Subdivide, TJunctionFix::GhostVertex];

    pub fn name(self) -> &'static str {
        match self {
            TJunctionFix::Subdivide => "subdivide",
            TJunctionFix::GhostVertex => "ghost vertex",
        }
    }

    /// The mesh with `junctions` fixed this way.
    pub fn apply(self, mesh: &Mesh, junctions: &[TJunction]) -> Result<Mesh> {
        match self {
            TJunctionFix::Subdivide => mesh.subdivided(junctions),
            TJunctionFix::GhostVertex => mesh.ghost_vertex_fixed(junctions),
        }
    }
}

/// One T-junction and the seam across its edge before and after each fix.
#[derive(Clone, Debug)]
pub struct JunctionSeams {
    /// The object (index into the prepared scene) whose mesh has the junction.
    pub object: usize,
    /// Indices into that object's prepared mesh.
    pub junction: TJunction,
    pub before: Seam,
    /// The seam after each of the study's fixes, in their order.
    pub after: Vec<Seam>,
}

/// The scene with one fix applied, and its Gouraud render.
#[derive(Clone, Debug)]
pub struct FixedRender {
    pub fix: TJunctionFix,
    pub prepared: Prepared,
    pub framebuffer: Framebuffer,
}

#[derive(Clone, Debug)]
pub struct TJunctionStudy {
    pub junctions: Vec<JunctionSeams>,
    /// The Gouraud render before any fix.
    pub before: Framebuffer,
    /// One per fix, in the order asked for.
    pub fixed: Vec<FixedRender>,
}

impl TJunctionStudy {
    /// The decision: every fix leaves every seam at most [`SEAM_TOLERANCE`].
    pub fn fixes_close_every_seam(&self) -> bool {
        self.junctions
            .iter()
            .flat_map(|j| &j.after)
            .all(|s| s.max_jump <= SEAM_TOLERANCE)
    }
}

/// Every T-junction of `prepared`'s meshes (within [`T_JUNCTION_TOLERANCE`]), and the Gouraud
/// seam across its edge before and after each of `fixes`.
pub fn t_junction_study(prepared: &Prepared, fixes: &[TJunctionFix]) -> Result<TJunctionStudy> {
    let found: Vec<(usize, TJunction)> = prepared
        .objects
        .iter()
        .enumerate()
        .flat_map(|(object, o)| {
            o.mesh
                .t_junctions(T_JUNCTION_TOLERANCE)
                .into_iter()
                .map(move |junction| (object, junction))
        })
        .collect();
    let before = draw(prepared, ShadingModel::Gouraud)?;
    let fixed = fixes
        .iter()
        .map(|&fix| {
            let prepared = with_fixed_meshes(prepared, |mesh, junctions| fix.apply(mesh, junctions))?;
            let framebuffer = draw(&prepared, ShadingModel::Gouraud)?;
            Ok(FixedRender {
                fix,
                prepared,
                framebuffer,
            })
        })
        .collect::<Result<Vec<_>>>()?;
    let projector = Projector::new(&prepared.camera, Viewport::new(prepared.width, prepared.height)?);
    let junctions = found
        .into_iter()
        .map(|(object, junction)| {
            let mesh = &prepared.objects[object].mesh;
            let (a, b) = (mesh.position(junction.edge.0), mesh.position(junction.edge.1));
            let c = [mesh.position(junction.vertex)];
            let seam_in = |fb: &Framebuffer| seam(fb, &projector, a, b, &c);
            JunctionSeams {
                object,
                junction,
                before: seam_in(&before),
                after: fixed.iter().map(|f| seam_in(&f.framebuffer)).collect(),
            }
        })
        .collect();
    Ok(TJunctionStudy {
        junctions,
        before,
        fixed,
    })
}
