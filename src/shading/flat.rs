//! Flat shading: one lighting evaluation per polygon, its colour on every pixel it covers.
//!
//! In: a polygon's centre (the vertex average) or (GL's [`FlatRule`]) its last vertex, with
//! its face normal or ([`FlatNormal`]) the last vertex's normal. Out: one colour per visible
//! polygon (clamped there when [`Clamp::Vertex`]); spans painted with it; no attribute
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
    /// The polygon's colour.
    type Paint = Rgb<f64>;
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
    fn polygon(&self, _: &Object<'_>, lit: &Self::Lit, polygon: usize, _: &mut Vec<f64>) -> Rgb<f64> {
        lit[polygon]
    }

    #[inline(always)]
    fn span<T: Real>(&self, colour: Rgb<f64>, span: &Span<'_>, pixels: SpanPixels<'_>, _: &mut ()) -> u64 {
        let (colours, ids, polygon) = (pixels.colour, pixels.ids, span.polygon);
        sink::walk::<T, 0>(span, pixels.depth, |i, _| {
            colours[i] = colour;
            ids[i] = polygon;
        })
    }

    fn finish<T: Real, K: Kernel<T>>(&self, _: &K, _: &(), _: &mut BandBuffers<'_>) -> Evaluations {
        Evaluations::default()
    }
}
