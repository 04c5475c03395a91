//! The cylinder around +Y, centred at the origin, optionally closed by caps.
//!
//! In: radius, height, slices ≥ 3, stacks ≥ 1, caps or not.
//! Out: `stacks + 1` rings of `slices` vertices from y = +h/2 down to −h/2 (same angular
//! layout as the UV sphere: `x = r sin θ`, `z = r cos θ`), `slices·stacks` side quads; with
//! caps, two `slices`-gons (convex, kept whole) on their own rim vertices, facing ±Y. Exact
//! normals: radial `(x, 0, z)/r` on the side, ±Y on the caps.

use super::{Primitive, Surface, assemble, check_count, check_size, check_vertex_count};
use crate::error::Result;
use crate::math::try_normalize;
use glam::DVec3;
use std::f64::consts::TAU;

/// Relative tolerance deciding whether a point is inside a cap rather than on the side.
const CAP_TOLERANCE: f64 = 1e-9;

impl Primitive {
    pub fn cylinder(radius: f64, height: f64, slices: usize, stacks: usize, caps: bool) -> Result<Primitive> {
        check_size("cylinder radius", radius)?;
        check_size("cylinder height", height)?;
        check_count("cylinder slices", slices, 3)?;
        check_count("cylinder stacks", stacks, 1)?;
        let cap_vertices = if caps { 2 * slices as u128 } else { 0 };
        check_vertex_count("cylinder", slices as u128 * (stacks as u128 + 1) + cap_vertices)?;
        let rim = |j: usize| {
            let theta = TAU * j as f64 / slices as f64;
            DVec3::new(theta.sin(), 0.0, theta.cos())
        };
        let y = |k: usize| height / 2.0 - height * k as f64 / stacks as f64;
        let mut positions: Vec<DVec3> = (0..=stacks)
            .flat_map(|k| (0..slices).map(move |j| rim(j) * radius + DVec3::Y * y(k)))
            .collect();
        let mut normals: Vec<DVec3> = (0..=stacks).flat_map(|_| (0..slices).map(rim)).collect();
        let ring = |k: usize, j: usize| k * slices + j % slices;
        let mut polygons: Vec<Vec<usize>> = (0..stacks)
            .flat_map(|k| {
                (0..slices).map(move |j| vec![ring(k, j), ring(k + 1, j), ring(k + 1, j + 1), ring(k, j + 1)])
            })
            .collect();
        if caps {
            add_caps(&mut positions, &mut normals, &mut polygons, slices);
        }
        let surface = Surface::Cylinder {
            centre: DVec3::ZERO,
            axis: DVec3::Y,
            radius,
            half_height: height / 2.0,
            caps,
        };
        assemble(positions, polygons, surface, Some(normals))
    }
}

/// Copies the top and bottom rings as cap vertices; the top cap runs with θ (counter-clockwise
/// seen from +Y), the bottom one against it.
fn add_caps(
    positions: &mut Vec<DVec3>,
    normals: &mut Vec<DVec3>,
    polygons: &mut Vec<Vec<usize>>,
    slices: usize,
) {
    let bottom_ring = positions.len() - slices;
    for (ring, normal) in [(0, DVec3::Y), (bottom_ring, -DVec3::Y)] {
        let first = positions.len();
        for j in 0..slices {
            positions.push(positions[ring + j]);
            normals.push(normal);
        }
        let cap: Vec<usize> = (first..first + slices).collect();
        polygons.push(if normal.y > 0.0 {
            cap
        } else {
            cap.into_iter().rev().collect()
        });
    }
}

/// The exact normal at `offset` from the centre (see [`super::Surface::exact_normal`]).
pub(super) fn exact_normal(
    offset: DVec3,
    axis: DVec3,
    radius: f64,
    half_height: f64,
    caps: bool,
) -> Option<DVec3> {
    let along = offset.dot(axis);
    let radial = offset - axis * along;
    let on_cap_plane = (along.abs() - half_height).abs() <= CAP_TOLERANCE * half_height;
    let inside_rim = radial.length() < radius * (1.0 - CAP_TOLERANCE);
    if caps && on_cap_plane && inside_rim {
        return Some(axis * along.signum());
    }
    try_normalize(radial)
}
