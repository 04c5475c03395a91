//! Phong shading: normals (and positions) interpolated, renormalized and lit per pixel,
//! after every polygon of a band is drawn.
//!
//! In: each vertex's normal and position as six attributes; the face normal of every polygon
//! by id (the fallback where interpolated normals cancel). Out: per pixel passing the depth
//! test, the interpolated surface ([`Surfaces`]); then each visible pixel of the band lit
//! once, eight pixels of one object at a time ([`Kernel::shade_lanes`]), the rest one by one.
//! Invariant: the colours do not depend on which pixels went eight at a time: a lane equals
//! [`Kernel::shade`] of its pixel bit for bit, and a pixel the lanes cannot light goes through
//! `Phong::light_pixel`.

use super::lanes::{LANES, Lanes};
use super::{BandBuffers, Evaluations, Kernel, Model, Object, Record, SpanPixels, sink};
use crate::math::{Real, Vector3, try_normalize};
use crate::raster::{PolygonIdBuffer, Span};
use glam::DVec3;

/// Phong shading.
#[derive(Clone, Debug, PartialEq)]
pub struct Phong {
    /// Every polygon's face normal by polygon id (all objects, in order).
    face_normals: Vec<Option<DVec3>>,
}

impl Phong {
    /// Phong shading of polygons whose face normals, by id, are `face_normals`.
    pub fn new(face_normals: Vec<Option<DVec3>>) -> Self {
        Phong { face_normals }
    }
}

/// Per pixel of a band: the interpolated normal and position, the object. Valid only where
/// the band's polygon id is not `NONE` (written with it); never cleared.
pub struct Surfaces<T: Real> {
    normal: Vec<[T; 3]>,
    position: Vec<[T; 3]>,
    object: Vec<u32>,
}

impl<T: Real> Record for Surfaces<T> {
    fn empty() -> Self {
        Surfaces {
            normal: Vec::new(),
            position: Vec::new(),
            object: Vec::new(),
        }
    }

    fn reserve(&mut self, pixels: usize) {
        if self.normal.len() < pixels {
            fn grow<V: Copy>(v: &mut Vec<V>, pixels: usize, value: V) {
                *v = Vec::with_capacity(pixels);
                crate::raster::advise_huge_pages(v);
                v.resize(pixels, value);
            }
            grow(&mut self.normal, pixels, [T::ZERO; 3]);
            grow(&mut self.position, pixels, [T::ZERO; 3]);
            grow(&mut self.object, pixels, 0);
        }
    }
}

impl Model for Phong {
    /// The vertex normal `x, y, z`, then the position `x, y, z`.
    const ATTRIBUTES: usize = 6;
    /// The polygon's object (its material in the kernel).
    type Paint = u32;
    /// Nothing: Phong lights after rasterizing.
    type Lit = ();
    type Record<T: Real> = Surfaces<T>;

    fn light<T: Real, K: Kernel<T>>(&self, _: &K, _: &Object<'_>, _: &[bool]) -> ((), Evaluations) {
        ((), Evaluations::default())
    }

    #[inline]
    fn polygon(&self, object: &Object<'_>, _: &(), polygon: usize, attributes: &mut Vec<f64>) -> u32 {
        for &v in object.mesh.polygon(polygon) {
            attributes.extend(object.normals[v].to_array());
            attributes.extend(object.mesh.position(v).to_array());
        }
        object.index as u32
    }

    #[inline(always)]
    fn span<T: Real>(
        &self,
        object: u32,
        span: &Span<'_>,
        pixels: SpanPixels<'_>,
        s: &mut Surfaces<T>,
    ) -> u64 {
        let range = pixels.start..pixels.start + pixels.ids.len();
        let (normal, position, objects) = (
            &mut s.normal[range.clone()],
            &mut s.position[range.clone()],
            &mut s.object[range],
        );
        let (ids, polygon) = (pixels.ids, span.polygon);
        sink::walk::<T, 6>(span, pixels.depth, |i, a| {
            normal[i] = [a[0], a[1], a[2]];
            position[i] = [a[3], a[4], a[5]];
            objects[i] = object;
            ids[i] = polygon;
        })
    }

    /// Phong's second pass: each visible pixel's normal renormalized and lit, once. Runs of
    /// [`LANES`] pixels of one object are lit together ([`Kernel::shade_lanes`], vectorized);
    /// a pixel the lanes could not light, and the rest, go one by one (`Phong::light_pixel`):
    /// the same colours either way.
    fn finish<T: Real, K: Kernel<T>>(
        &self,
        kernel: &K,
        surfaces: &Surfaces<T>,
        band: &mut BandBuffers<'_>,
    ) -> Evaluations {
        let mut evaluations = Evaluations::default();
        let pixels = band.ids.len();
        let mut start = 0;
        while start + LANES <= pixels {
            let block = start..start + LANES;
            start += LANES;
            let ids: &[u32; LANES] = band.ids[block.clone()].try_into().expect("LANES ids");
            let Some(first) = ids.iter().position(|&id| id != PolygonIdBuffer::NONE) else {
                continue;
            };
            let object = surfaces.object[block.start + first];
            let one_object = (0..LANES)
                .all(|k| ids[k] == PolygonIdBuffer::NONE || surfaces.object[block.start + k] == object);
            if !one_object {
                for i in block {
                    self.light_pixel(kernel, surfaces, band, &mut evaluations, i);
                }
                continue;
            }
            // Uncovered lanes hold stale surfaces: lit with the rest, their colours dropped.
            let p = Lanes::from_fn(|k| surfaces.position[block.start + k]);
            let n = Lanes::from_fn(|k| surfaces.normal[block.start + k]);
            let (colours, lit) = kernel.shade_lanes(object as usize, &p, &n);
            for k in 0..LANES {
                let i = block.start + k;
                if band.ids[i] == PolygonIdBuffer::NONE {
                    continue;
                }
                if lit[k] {
                    evaluations.count += 1;
                    band.colour[i] = colours[k].to_f64();
                } else {
                    self.light_pixel(kernel, surfaces, band, &mut evaluations, i);
                }
            }
        }
        for i in start..pixels {
            self.light_pixel(kernel, surfaces, band, &mut evaluations, i);
        }
        evaluations
    }
}

impl Phong {
    /// One pixel of Phong's second pass (nothing where no polygon covers it).
    fn light_pixel<T: Real, K: Kernel<T>>(
        &self,
        kernel: &K,
        surfaces: &Surfaces<T>,
        band: &mut BandBuffers<'_>,
        evaluations: &mut Evaluations,
        i: usize,
    ) {
        let id = band.ids[i];
        if id == PolygonIdBuffer::NONE {
            return;
        }
        let v = |a: [T; 3]| T::Vec3::new(a[0], a[1], a[2]);
        let (object, position) = (surfaces.object[i] as usize, v(surfaces.position[i]));
        let normal = v(surfaces.normal[i]);
        let normal = if try_normalize(normal).is_some() {
            normal
        } else {
            // The interpolated normals cancel: fall back to the polygon's face normal.
            let face = self.face_normals.get(id as usize).copied().flatten();
            T::Vec3::from_f64(face.unwrap_or(DVec3::Z))
        };
        let c = kernel.shade(object, position, normal);
        evaluations.add(c.is_none());
        band.colour[i] = c.unwrap_or_else(|| kernel.ambient(object)).to_f64();
    }
}
