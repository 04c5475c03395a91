//! Lighting at points before rasterization: flat's one point per polygon and Gouraud's one
//! per vertex, [`LANES`] points at a time.
//!
//! In: a lighting [`Kernel`], an object, `count` slots each holding a point (position and
//! normal, f64) or nothing. Out: per slot the colour in f64 (the ambient where the lighting
//! has no direction), and the [`Evaluations`] made.
//! Invariant: the colours are those of lighting each point on its own ([`colour`]): a lane
//! [`Kernel::shade_lanes`] cannot light goes through [`colour`] too.

use super::Evaluations;
use super::kernel::{Kernel, lit};
use super::lanes::{LANES, Lanes};
use crate::math::simd::{Simd, Vectorized};
use crate::math::{Real, Rgb, Vector3};
use glam::DVec3;
use rayon::prelude::*;
use std::marker::PhantomData;

/// The colour at a point (f64), or the ambient where the lighting has no direction (`true`).
pub fn colour<T: Real, K: Kernel<T>>(kernel: &K, object: usize, p: DVec3, n: DVec3) -> (Rgb<f64>, bool) {
    match kernel.shade(object, T::Vec3::from_f64(p), T::Vec3::from_f64(n)) {
        Some(c) => (c.to_f64(), false),
        None => (kernel.ambient(object).to_f64(), true),
    }
}

/// The colours at `count` points (`point(i)`: position and normal, `None` where no colour
/// is needed: its colour is left black and not counted). In parallel, [`LANES`] points at a
/// time through [`Kernel::shade_lanes`], compiled for the [`Simd`] level chosen.
pub fn light_points<T: Real, K: Kernel<T>>(
    kernel: &K,
    object: usize,
    count: usize,
    point: impl Fn(usize) -> Option<(DVec3, DVec3)> + Sync,
) -> (Vec<Rgb<f64>>, Evaluations) {
    let mut out = vec![Rgb::zero(); count];
    let simd = Simd::chosen();
    let evaluations = out
        .par_chunks_mut(LANES * 64)
        .enumerate()
        .map(|(c, out)| {
            let first = c * LANES * 64;
            simd.run(Chunk {
                kernel,
                object,
                first,
                out,
                point: &point,
                precision: PhantomData,
            })
        })
        .reduce(Evaluations::default, Evaluations::plus);
    (out, evaluations)
}

/// The points from `first` whose colours go to `out`, for [`Simd::run`].
struct Chunk<'a, T, K, P> {
    kernel: &'a K,
    object: usize,
    first: usize,
    out: &'a mut [Rgb<f64>],
    point: &'a P,
    precision: PhantomData<T>,
}

impl<T: Real, K: Kernel<T>, P: Fn(usize) -> Option<(DVec3, DVec3)>> Vectorized for Chunk<'_, T, K, P> {
    type Output = Evaluations;
    #[inline(always)]
    fn run(self) -> Evaluations {
        let Chunk {
            kernel,
            object,
            first,
            out,
            point,
            ..
        } = self;
        let mut evaluations = Evaluations::default();
        for (b, block) in out.chunks_mut(LANES).enumerate() {
            let start = first + b * LANES;
            let points: [Option<(DVec3, DVec3)>; LANES] =
                std::array::from_fn(|k| if k < block.len() { point(start + k) } else { None });
            let Some(&Some(any)) = points.iter().find(|p| p.is_some()) else {
                continue;
            };
            // Lanes without a point repeat one that has (their colours are dropped).
            let point = |k: usize| points[k].unwrap_or(any);
            let p = Lanes::<T>::from_fn(|k| T::Vec3::from_f64(point(k).0).to_array());
            let n = Lanes::<T>::from_fn(|k| T::Vec3::from_f64(point(k).1).to_array());
            let lit_colours = kernel.shade_lanes(object, &p, &n);
            for (k, slot) in block.iter_mut().enumerate() {
                if let Some((position, normal)) = points[k] {
                    let (c, degenerate) = match lit(&lit_colours[k]) {
                        true => (lit_colours[k].to_f64(), false),
                        false => colour::<T, K>(kernel, object, position, normal),
                    };
                    *slot = c;
                    evaluations.add(degenerate);
                }
            }
        }
        evaluations
    }
}
