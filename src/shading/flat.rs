//! Flat shading: one lighting evaluation per polygon, its colour on every pixel it covers.
//!
//! In: a polygon's centre (the vertex average) or (GL's [`FlatRule`]) its last vertex, with
//! its face normal or ([`FlatNormal`]) the last vertex's normal. Out: one colour per visible
//! polygon (clamped there when [`Clamp::Vertex`]), by polygon id, which the resolve gives
//! every pixel the polygon won (its spans write only depth and id); no attribute
//! interpolated, nothing lit after rasterizing.

use super::points::light_points;
use super::{BandBuffers, Clamp, Evaluations, FlatNormal, FlatRule, Kernel, Model, Object, SpanPixels, sink};
use crate::math::{Real, Rgb};
use crate::raster::Span;
use glam::DVec3;

/// Flat shading, lit at the point `rule` names with the normal `normal` names, its colour
/// clamped as `clamp` says.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Flat {
    pub rule: FlatRule,
    pub normal: FlatNormal,
    pub clamp: Clamp,
}

impl Flat {
    /// Where polygon `p` is lit: its centre or its provoking (last) vertex, with its face
    /// normal or that vertex's normal.
    fn point(&self, object: &Object<'_>, p: usize) -> (DVec3, DVec3) {
        let mesh = object.mesh;
        let last = || *mesh.polygon(p).last().unwrap_or(&0);
        let position = match self.rule {
            FlatRule::Centre => object.centres[p],
            FlatRule::ProvokingVertex => mesh.position(last()),
        };
        let normal = match self.normal {
            FlatNormal::Face => object.face_normals[p].unwrap_or(DVec3::Z),
            FlatNormal::Provoking => object.normals[last()],
        };
        (position, normal)
    }
}

impl Model for Flat {
    const ATTRIBUTES: usize = 0;
    /// Nothing: a polygon's colour is looked up by its id when the band is resolved.
    type Paint = ();
    /// A colour per polygon (black where not visible).
    type Lit = Vec<Rgb<f64>>;
    type Record<T: Real> = ();

    fn light<T: Real, K: Kernel<T>>(
        &self,
        kernel: &K,
        object: &Object<'_>,
        visible: &[bool],
    ) -> (Vec<Rgb<f64>>, Evaluations) {
        let (mut colours, evaluations) =
            light_points::<T, K>(kernel, object.index, object.mesh.polygon_count(), |p| {
                visible[p].then(|| self.point(object, p))
            });
        self.clamp.apply(&mut colours);
        (colours, evaluations)
    }

    #[inline]
    fn polygon(&self, _: &Object<'_>, _: &Self::Lit, _: usize, _: &mut Vec<f64>) {}

    /// The colour of every pixel a polygon covers is its own: the spans write none.
    fn colours_by_polygon(lit: Vec<Rgb<f64>>) -> Option<Vec<Rgb<f64>>> {
        Some(lit)
    }

    /// Depth and id only: the resolve gives a covered pixel its polygon's colour
    /// ([`Model::colours_by_polygon`]), so no colour is stored per pixel.
    #[inline(always)]
    fn span<T: Real>(&self, _: (), span: &Span<'_>, pixels: SpanPixels<'_>, _: &mut ()) -> u64 {
        let (ids, polygon) = (pixels.ids, span.polygon);
        sink::walk::<T, 0>(span, pixels.depth, |i, _| ids[i] = polygon)
    }

    fn finish<T: Real, K: Kernel<T>>(&self, _: &K, _: &(), _: &mut BandBuffers<'_>) -> Evaluations {
        Evaluations::default()
    }
}
