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
            // Each point straight into its lane (as an array of the points first, every
            // point went through the stack in pieces its loads could not forward from).
            let zero = Lanes::<T>::splat(T::Vec3::new(T::ZERO, T::ZERO, T::ZERO));
            let (mut p, mut n) = (zero, zero);
            let mut present = [false; LANES];
            for (k, present) in present.iter_mut().enumerate().take(block.len()) {
                if let Some((position, normal)) = point(start + k) {
                    p.set(k, T::Vec3::from_f64(position));
                    n.set(k, T::Vec3::from_f64(normal));
                    *present = true;
                }
            }
            let Some(any) = present.iter().position(|&p| p) else {
                continue;
            };
            // Lanes without a point repeat one that has (their colours are dropped).
            for k in (0..LANES).filter(|&k| !present[k]) {
                p.set(k, p.lane(any));
                n.set(k, n.lane(any));
            }
            let lit_colours = kernel.shade_lanes(object, &p, &n);
            for (k, slot) in block.iter_mut().enumerate().filter(|&(k, _)| present[k]) {
                let (c, degenerate) = match lit(&lit_colours.lane(k)) {
                    true => (lit_colours.lane(k).to_f64(), false),
                    // rare: the lanes could not light it (no direction): alone, in f64 input
                    false => match point(start + k) {
                        Some((position, normal)) => colour::<T, K>(kernel, object, position, normal),
                        None => continue,
                    },
                };
                *slot = c;
                evaluations.add(degenerate);
            }
        }
        evaluations
    }
}
