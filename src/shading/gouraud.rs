//! Gouraud shading: one lighting evaluation per vertex, the colours interpolated along the
//! edges and then across each scanline.
//!
//! In: the vertices of the visible polygons, each with its vertex normal. Out: one colour
//! per such vertex (each mesh vertex lit once, however many polygons share it; clamped there
//! when [`Clamp::Vertex`], as GL clamps before interpolating), carried as the vertices' three
//! attributes; spans painted with the interpolated colour; nothing lit
//! after rasterizing.

use super::points::light_points;
use super::{BandBuffers, Clamp, Evaluations, Kernel, Model, Object, SpanPixels, sink};
use crate::math::{Real, Rgb};
use crate::raster::Span;

/// Gouraud shading, its vertex colours clamped as `clamp` says.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Gouraud {
    pub clamp: Clamp,
}

impl Model for Gouraud {
    /// The vertex colour, `r, g, b`.
    const ATTRIBUTES: usize = 3;
    /// Nothing: the colour is in the attributes.
    type Paint = ();
    /// A colour per vertex (black where no visible polygon uses it).
    type Lit = Vec<Rgb<f64>>;
    type Record<T: Real> = ();

    fn light<T: Real, K: Kernel<T>>(
        &self,
        kernel: &K,
        object: &Object<'_>,
        visible: &[bool],
    ) -> (Vec<Rgb<f64>>, Evaluations) {
        let mesh = object.mesh;
        let mut needed = vec![false; mesh.vertex_count()];
        for p in (0..mesh.polygon_count()).filter(|&p| visible[p]) {
            mesh.polygon(p).iter().for_each(|&v| needed[v] = true);
        }
        let (mut colours, evaluations) =
            light_points::<T, K>(kernel, object.index, mesh.vertex_count(), |v| {
                needed[v].then(|| (mesh.position(v), object.normals[v]))
            });
        self.clamp.apply(&mut colours);
        (colours, evaluations)
    }

    #[inline(always)]
    fn polygon(&self, object: &Object<'_>, lit: &Self::Lit, polygon: usize, attributes: &mut Vec<f64>) {
        let corners = object.mesh.polygon(polygon);
        corners.iter().for_each(|&v| attributes.extend(lit[v].channels()));
    }

    #[inline(always)]
    fn span<T: Real>(&self, _: (), span: &Span<'_>, pixels: SpanPixels<'_>, _: &mut ()) -> u64 {
        let (colours, ids, polygon) = (pixels.colour, pixels.ids, span.polygon);
        sink::walk::<T, 3>(span, pixels.depth, |i, a| {
            colours[i] = Rgb::new(a[0].to_f64(), a[1].to_f64(), a[2].to_f64());
            ids[i] = polygon;
        })
    }

    fn finish<T: Real, K: Kernel<T>>(&self, _: &K, _: &(), _: &mut BandBuffers<'_>) -> Evaluations {
        Evaluations::default()
    }
}
