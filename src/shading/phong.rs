//! Phong shading: normals (and positions) interpolated, renormalized and lit per pixel,
//! after every polygon of a band is drawn.
//!
//! In: each vertex's normal and position as six attributes; the face normal of every polygon
//! by id (the fallback where interpolated normals cancel). Out: per pixel passing the depth
//! test, the interpolated surface ([`Surfaces`]); then each visible pixel of the band lit
//! once, eight pixels of one object at a time, two such blocks a call where they follow each
//! other ([`Kernel::shade_pair`], else [`Kernel::shade_lanes`]), the rest one by one.
//! Invariant: the colours do not depend on which pixels went eight at a time: a lane equals
//! [`Kernel::shade`] of its pixel bit for bit, and a pixel the lanes cannot light goes through
//! `Phong::light_pixel`.

use super::lanes::{Colours, LANES, Lanes};
use super::{BandBuffers, Evaluations, Kernel, Model, Object, Record, SpanPixels, sink};
use crate::math::simd::{Simd, Vectorized};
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
/// the band's polygon id is not `NONE` (written with it); never cleared. The surfaces lie in
/// blocks of [`LANES`] pixels, a block holding each component of its pixels side by side
/// (`N_x` of its eight pixels, then `N_y`, … `P_z`): a pixel's six values are written to one
/// block, and eight pixels load as the lanes they are lit in. (Gathered lane by lane from
/// `[x, y, z]` triples, the lanes were stores their loads could not forward from.)
pub struct Surfaces<T: Real> {
    blocks: Vec<[[T; LANES]; 6]>,
    object: Vec<u32>,
}

/// Pixel `i`'s six values (`N`, then `P`) into its block of `blocks`.
#[inline(always)]
fn put<T: Real>(blocks: &mut [[[T; LANES]; 6]], i: usize, values: [T; 6]) {
    let (b, k) = (&mut blocks[i / LANES], i % LANES);
    for c in 0..6 {
        b[c][k] = values[c];
    }
}

impl<T: Real> Surfaces<T> {
    /// Pixel `i`'s normal and position.
    fn surface(&self, i: usize) -> (T::Vec3, T::Vec3) {
        let (b, k) = (&self.blocks[i / LANES], i % LANES);
        let v = |c: usize| T::Vec3::new(b[c][k], b[c + 1][k], b[c + 2][k]);
        (v(0), v(3))
    }

    /// The normals and positions of the block of `LANES` pixels from `start` (a multiple of
    /// `LANES`), lane `k` pixel `start + k`.
    #[inline(always)]
    fn lanes(&self, start: usize) -> (Lanes<T>, Lanes<T>) {
        let b = &self.blocks[start / LANES];
        let lanes = |c: usize| Lanes {
            x: b[c],
            y: b[c + 1],
            z: b[c + 2],
        };
        (lanes(0), lanes(3))
    }
}

impl<T: Real> Record for Surfaces<T> {
    // six values (N, P) and the object
    const BYTES_PER_PIXEL: u64 = 6 * std::mem::size_of::<T>() as u64 + 4;
    fn empty() -> Self {
        Surfaces {
            blocks: Vec::new(),
            object: Vec::new(),
        }
    }

    fn reserve(&mut self, pixels: usize) {
        if self.object.len() < pixels {
            fn grow<V: Copy>(v: &mut Vec<V>, n: usize, value: V) {
                *v = Vec::with_capacity(n);
                crate::raster::advise_huge_pages(v);
                v.resize(n, value);
            }
            grow(&mut self.blocks, pixels.div_ceil(LANES), [[T::ZERO; LANES]; 6]);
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

    #[inline(always)]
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
        let start = pixels.start;
        // (the blocks as a slice: through the `Vec`, its pointer and length were loaded again
        // for every pixel, after the stores before)
        let (blocks, objects) = (&mut s.blocks[..], &mut s.object[start..start + pixels.ids.len()]);
        let (ids, polygon) = (pixels.ids, span.polygon);
        sink::walk::<T, 6>(span, pixels.depth, |i, a| {
            put(blocks, start + i, a);
            objects[i] = object;
            ids[i] = polygon;
        })
    }

    /// Phong's second pass: each visible pixel's normal renormalized and lit, once. Runs of
    /// [`LANES`] pixels of one object are lit together, two such blocks a call where they
    /// follow each other ([`Kernel::shade_pair`], else [`Kernel::shade_lanes`], vectorized);
    /// a pixel the lanes could not light, and the rest, go one by one (`Phong::light_pixel`):
    /// the same colours either way.
    /// Compiled for the [`Simd`] level chosen ([`Simd::chosen`]).
    fn finish<T: Real, K: Kernel<T>>(
        &self,
        kernel: &K,
        surfaces: &Surfaces<T>,
        band: &mut BandBuffers<'_>,
    ) -> Evaluations {
        Simd::chosen().run(LightBand {
            phong: self,
            kernel,
            surfaces,
            band,
            evaluations: Evaluations::default(),
        })
    }
}

/// [`Model::finish`]'s work, for [`Simd::run`]: the pass over one band and the evaluations
/// it made.
struct LightBand<'a, 'b, T: Real, K> {
    phong: &'a Phong,
    kernel: &'a K,
    surfaces: &'a Surfaces<T>,
    band: &'a mut BandBuffers<'b>,
    evaluations: Evaluations,
}

impl<T: Real, K: Kernel<T>> Vectorized for LightBand<'_, '_, T, K> {
    type Output = Evaluations;
    /// Phong's second pass over a band (see [`Model::finish`]): the blocks of the rows the
    /// spans touched.
    #[inline(always)]
    fn run(mut self) -> Evaluations {
        let touched = self.band.touched.pixels(self.band.width);
        // A covered block of one object waiting for a second of the same object, to be lit
        // together (its first pixel, its object).
        let mut waiting: Option<(usize, u32)> = None;
        let mut start = touched.start / LANES * LANES;
        while start + LANES <= touched.end {
            self.visit(start, &mut waiting);
            start += LANES;
        }
        if let Some((earlier, o)) = waiting {
            self.block(earlier, o);
        }
        // the touched pixels after the last whole block
        (start..touched.end).for_each(|i| self.pixel(i));
        self.evaluations
    }
}

impl<T: Real, K: Kernel<T>> LightBand<'_, '_, T, K> {
    /// The block of [`LANES`] pixels from `start`: nothing if no polygon covers it; lit pixel
    /// by pixel if it holds more than one object; else paired with the block `waiting`, or
    /// left waiting itself.
    #[inline(always)]
    fn visit(&mut self, start: usize, waiting: &mut Option<(usize, u32)>) {
        let (kernel, surfaces) = (self.kernel, self.surfaces);
        let block = start..start + LANES;
        let ids: [u32; LANES] = self.band.ids[block.clone()].try_into().expect("LANES ids");
        let none = PolygonIdBuffer::NONE;
        // Most blocks of a frame are background: one test, not a branch per pixel.
        if PolygonIdBuffer::none_of(&ids) {
            return;
        }
        let first = ids.iter().position(|&id| id != none).expect("a covered pixel");
        let objects = &surfaces.object[block.clone()];
        let object = objects[first];
        let one_object = (0..LANES).fold(true, |all, k| all & ((ids[k] == none) | (objects[k] == object)));
        if !one_object {
            block.for_each(|i| self.pixel(i));
            return;
        }
        match waiting.take() {
            Some((earlier, o)) if o == object => {
                let (n0, p0) = surfaces.lanes(earlier);
                let (n1, p1) = surfaces.lanes(start);
                let (c0, c1) = kernel.shade_pair(object as usize, (&p0, &n0), (&p1, &n1));
                self.store(earlier, &c0);
                self.store(start, &c1);
            }
            Some((earlier, o)) => {
                self.block(earlier, o);
                *waiting = Some((start, object));
            }
            None => *waiting = Some((start, object)),
        }
    }

    /// One pixel lit on its own (`Phong::light_pixel`).
    #[inline(always)]
    fn pixel(&mut self, i: usize) {
        let (kernel, surfaces) = (self.kernel, self.surfaces);
        self.phong
            .light_pixel(kernel, surfaces, self.band, &mut self.evaluations, i);
    }

    /// The block of one object from pixel `start` lit alone ([`Kernel::shade_lanes`]).
    #[inline(always)]
    fn block(&mut self, start: usize, object: u32) {
        let (n, p) = self.surfaces.lanes(start);
        let colours = self.kernel.shade_lanes(object as usize, &p, &n);
        self.store(start, &colours);
    }

    /// A block's colours from the lanes into the band; the covered pixels the lanes could not
    /// light (a zero interpolated normal) lit one by one.
    #[inline(always)]
    fn store(&mut self, start: usize, colours: &Colours<T>) {
        let block = start..start + LANES;
        // Uncovered lanes hold stale surfaces: lit with the rest. Every lane's colour is
        // written, without a branch per lane: an uncovered pixel's colour is never read
        // (the background replaces it).
        for (k, colour) in self.band.colour[block.clone()].iter_mut().enumerate() {
            *colour = colours.lane(k).to_f64();
        }
        let ids: [u32; LANES] = self.band.ids[block].try_into().expect("LANES ids");
        let none = PolygonIdBuffer::NONE;
        // the lanes as bits (lane `k` bit `k`): covered, and lit
        let covered = (0..LANES).fold(0_u64, |bits, k| bits | (u64::from(ids[k] != none) << k));
        let lit = colours.lit_bits();
        self.evaluations.count += u64::from((covered & lit).count_ones());
        // rare: a covered pixel the lanes could not light (a zero interpolated normal)
        let unlit = covered & !lit;
        if unlit != 0 {
            for k in (0..LANES).filter(|&k| unlit >> k & 1 == 1) {
                self.pixel(start + k);
            }
        }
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
        let object = surfaces.object[i] as usize;
        let (normal, position) = surfaces.surface(i);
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::illum::{Light, Lighting, Material, Viewer};
    use crate::math::{Rgb, xorshift};
    use crate::shading::kernel::{KernelInputs, Specialized};
    use crate::shading::sink::{Record, Touched};

    /// A kernel that counts the blocks lit eight at a time alone and in pairs (so a test can
    /// tell that the pass took both paths at all).
    struct Counting<'k, K> {
        kernel: &'k K,
        blocks: std::sync::atomic::AtomicUsize,
        pairs: std::sync::atomic::AtomicUsize,
    }

    impl<T: Real, K: Kernel<T>> Kernel<T> for Counting<'_, K> {
        fn shade(&self, object: usize, p: T::Vec3, n: T::Vec3) -> Option<Rgb<T>> {
            self.kernel.shade(object, p, n)
        }
        fn ambient(&self, object: usize) -> Rgb<T> {
            self.kernel.ambient(object)
        }
        // inlined like the real kernel's, so it is compiled for the pass's level
        #[inline(always)]
        fn shade_lanes<const L: usize>(
            &self,
            object: usize,
            p: &Lanes<T, L>,
            n: &Lanes<T, L>,
        ) -> Colours<T, L> {
            self.blocks.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
            self.kernel.shade_lanes(object, p, n)
        }
        #[inline(always)]
        fn shade_pair<const L: usize>(
            &self,
            object: usize,
            first: (&Lanes<T, L>, &Lanes<T, L>),
            second: (&Lanes<T, L>, &Lanes<T, L>),
        ) -> (Colours<T, L>, Colours<T, L>) {
            self.pairs.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
            self.kernel.shade_pair(object, first, second)
        }
    }

    /// The second pass over a band of random surfaces (uncovered pixels, two objects in runs,
    /// zero normals that fall back to the face normal, points on the point light where `L`
    /// has no direction; a band width that leaves a tail of fewer than eight pixels; a first
    /// block all background and a second all one object's; in the last third one object, so
    /// that blocks go in pairs), compiled for every [`Simd`] level this processor has,
    /// against every covered pixel lit on its own.
    /// Returns how many blocks went alone and how many calls lit pairs, over the levels.
    fn lanes_pass_against_one_by_one<T: Real>(seed: u64) -> (usize, usize) {
        let light = DVec3::new(0.5, 2.0, 3.0);
        let lighting = Lighting::new(
            Rgb::grey(0.3),
            vec![Light::point(light, Rgb::new(0.9, 0.8, 0.7)).expect("a light")],
        )
        .expect("lighting");
        let materials = vec![
            Material::plastic(),
            Material::new(Rgb::grey(0.1), Rgb::new(0.2, 0.5, 0.3), Rgb::grey(0.6), 7.0).expect("a material"),
        ];
        let inputs = KernelInputs {
            lighting: &lighting,
            materials,
            viewer: Viewer::Position(DVec3::new(0.0, 0.0, 5.0)),
        };
        // specular, a point light, a local viewer, colour, ambient
        let kernel = Specialized::<T, true, true, true, false, true>::new(&inputs);
        let (width, rows) = (37, 6);
        let pixels = width * rows;
        let phong = Phong::new(
            (0..4)
                .map(|p| Some(DVec3::new(0.0, p as f64, 1.0).normalize()))
                .collect(),
        );
        let mut random = xorshift(seed);
        let mut unit = move || (random() >> 11) as f64 / (1u64 << 53) as f64;
        let mut surfaces = Surfaces::<T>::empty();
        surfaces.reserve(pixels);
        let mut ids = vec![PolygonIdBuffer::NONE; pixels];
        let mut write = |i: usize, normal: DVec3, position: DVec3| {
            let [nx, ny, nz] = normal.to_array();
            let [px, py, pz] = position.to_array();
            put(&mut surfaces.blocks, i, [nx, ny, nz, px, py, pz].map(T::from_f64));
        };
        let mut object = 0;
        for (i, id) in ids.iter_mut().enumerate() {
            if unit() < 0.2 && 3 * i < 2 * pixels {
                object = 1 - object;
            }
            surfaces.object[i] = object;
            if unit() < 0.25 {
                continue;
            }
            *id = (unit() * 4.0) as u32;
            let mut normal = DVec3::new(unit() - 0.5, unit() - 0.5, unit());
            let mut position = DVec3::new(unit() - 0.5, unit() - 0.5, unit() - 0.5);
            match (unit() * 10.0) as u32 {
                0 => normal = DVec3::ZERO,
                1 => position = light,
                _ => {}
            }
            write(i, normal, position);
        }
        for i in 0..LANES {
            ids[i] = PolygonIdBuffer::NONE;
            let k = i as f64;
            (ids[LANES + i], surfaces.object[LANES + i]) = (1, 0);
            write(
                LANES + i,
                DVec3::new(0.1 * k, 0.2, 1.0),
                DVec3::new(0.1, -0.1 * k, 0.2),
            );
        }
        // Runs `pass` over a band of these ids, its colours cleared to −1; its evaluations
        // and colours.
        let run = |pass: &dyn Fn(&mut BandBuffers<'_>) -> Evaluations| {
            let (mut colour, mut depth, mut ids) =
                (vec![Rgb::grey(-1.0); pixels], vec![0.0; pixels], ids.clone());
            let mut band = BandBuffers {
                y0: 0,
                y1: rows as u32,
                width,
                colour: &mut colour,
                depth: &mut depth,
                ids: &mut ids,
                touched: Touched::whole(rows),
            };
            (pass(&mut band), colour)
        };
        let (alone, expected) = run(&|band| {
            let mut e = Evaluations::default();
            (0..pixels).for_each(|i| phong.light_pixel(&kernel, &surfaces, band, &mut e, i));
            e
        });
        assert!(
            alone.degenerate > 0 && alone.count > alone.degenerate,
            "{alone:?}"
        );
        let bits = |c: Rgb<f64>| c.channels().map(f64::to_bits);
        let (mut lone_blocks, mut pair_calls) = (0, 0);
        for simd in Simd::ALL.into_iter().filter(|s| s.available()) {
            let counting = Counting {
                kernel: &kernel,
                blocks: 0.into(),
                pairs: 0.into(),
            };
            let (lanes, colour) = run(&|band| {
                simd.run(LightBand {
                    phong: &phong,
                    kernel: &counting,
                    surfaces: &surfaces,
                    band,
                    evaluations: Evaluations::default(),
                })
            });
            let name = simd.name();
            lone_blocks += counting.blocks.into_inner();
            pair_calls += counting.pairs.into_inner();
            assert_eq!(lanes.count, alone.count, "{name}: evaluations");
            assert_eq!(lanes.degenerate, alone.degenerate, "{name}: degenerate points");
            for i in (0..pixels).filter(|&i| ids[i] != PolygonIdBuffer::NONE) {
                assert_eq!(bits(colour[i]), bits(expected[i]), "{name}: pixel {i}");
            }
        }
        (lone_blocks, pair_calls)
    }

    #[test]
    fn the_eight_lane_pass_at_every_simd_level_lights_every_covered_pixel_as_lighting_it_alone_does_bit_for_bit()
     {
        let (mut alone, mut pairs) = ([0; 2], [0; 2]);
        for seed in 1..=20 {
            let counts = [
                lanes_pass_against_one_by_one::<f32>(seed),
                lanes_pass_against_one_by_one::<f64>(seed),
            ];
            for (p, (a, b)) in counts.into_iter().enumerate() {
                (alone[p], pairs[p]) = (alone[p] + a, pairs[p] + b);
            }
        }
        // both paths taken, in each precision
        assert!(alone.iter().all(|&n| n > 0), "blocks lit alone: {alone:?}");
        assert!(pairs.iter().all(|&n| n > 0), "calls lighting pairs: {pairs:?}");
    }
}
