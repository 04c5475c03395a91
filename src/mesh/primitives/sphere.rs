//! UV sphere and icosphere, centred at the origin, +Y the pole axis.
//!
//! In: a radius, and slices × stacks (UV) or a subdivision level (icosphere).
//! Out: the [`Primitive`]; exact normals `p / r`.
//!
//! The UV sphere has exactly the peer renderer's layout (`mesa_render.py make_sphere`):
//! vertex 0 the north pole, then rings `k = 1 … stacks−1` at `φ = πk/stacks`
//! (`y = r cos φ`), each with `slices` vertices at `θ = 2πj/slices`
//! (`x = r sin φ sin θ`, `z = r sin φ cos θ`, θ = 0 towards +Z, the seam shared), the south
//! pole last. The caps are triangles `(N, r1[j], r1[j+1])` and `(r_last[j], S, r_last[j+1])`,
//! the bands quads `(r_k[j], r_{k+1}[j], r_{k+1}[j+1], r_k[j+1])`: the peer's two triangles
//! per quad, kept whole.

use super::{Primitive, Surface, assemble, check_count, check_size, check_vertex_count};
use crate::error::{Error, Result};
use glam::DVec3;
use std::collections::HashMap;
use std::f64::consts::{PI, TAU};

impl Primitive {
    /// A UV sphere: `2·slices` cap triangles and `slices·(stacks − 2)` quads
    /// (slices ≥ 3, stacks ≥ 2).
    pub fn uv_sphere(radius: f64, slices: usize, stacks: usize) -> Result<Primitive> {
        check_size("sphere radius", radius)?;
        check_count("sphere slices", slices, 3)?;
        check_count("sphere stacks", stacks, 2)?;
        check_vertex_count("uv sphere", 2 + slices as u128 * (stacks as u128 - 1))?;
        let positions = uv_positions(radius, slices, stacks);
        let polygons = uv_polygons(slices, stacks, positions.len() - 1);
        let normals = positions.iter().map(|&p| p / radius).collect();
        assemble(
            positions,
            polygons,
            Surface::Sphere {
                centre: DVec3::ZERO,
                radius,
            },
            Some(normals),
        )
    }

    /// An icosahedron whose triangles are split in four `subdivisions` times, every new vertex
    /// pushed out to the sphere: `20·4^s` triangles.
    pub fn icosphere(radius: f64, subdivisions: u32) -> Result<Primitive> {
        check_size("icosphere radius", radius)?;
        if subdivisions > super::MAX_ICOSPHERE_SUBDIVISIONS {
            return Err(Error::number(
                "icosphere subdivisions",
                subdivisions as f64,
                format!("a level from 0 to {}", super::MAX_ICOSPHERE_SUBDIVISIONS),
            ));
        }
        let (mut directions, mut triangles) = icosahedron();
        for _ in 0..subdivisions {
            triangles = subdivide(&mut directions, &triangles);
        }
        let positions = directions.iter().map(|&d| d * radius).collect();
        let polygons = triangles.iter().map(|t| t.to_vec()).collect();
        let surface = Surface::Sphere {
            centre: DVec3::ZERO,
            radius,
        };
        assemble(positions, polygons, surface, Some(directions))
    }
}

fn uv_positions(radius: f64, slices: usize, stacks: usize) -> Vec<DVec3> {
    let mut positions = vec![DVec3::Y * radius];
    for k in 1..stacks {
        let phi = PI * k as f64 / stacks as f64;
        let (ring, y) = (phi.sin(), phi.cos());
        for j in 0..slices {
            let theta = TAU * j as f64 / slices as f64;
            positions.push(DVec3::new(ring * theta.sin(), y, ring * theta.cos()) * radius);
        }
    }
    positions.push(-DVec3::Y * radius);
    positions
}

fn uv_polygons(slices: usize, stacks: usize, south: usize) -> Vec<Vec<usize>> {
    let ring = |k: usize, j: usize| 1 + (k - 1) * slices + j % slices;
    let mut polygons = Vec::with_capacity(slices * stacks);
    polygons.extend((0..slices).map(|j| vec![0, ring(1, j), ring(1, j + 1)]));
    for k in 1..stacks - 1 {
        polygons.extend(
            (0..slices).map(|j| vec![ring(k, j), ring(k + 1, j), ring(k + 1, j + 1), ring(k, j + 1)]),
        );
    }
    polygons.extend((0..slices).map(|j| vec![ring(stacks - 1, j), south, ring(stacks - 1, j + 1)]));
    polygons
}

/// The 12 unit vertices `(0, ±1, ±φ)` (cyclically, normalized) and 20 outward triangles.
fn icosahedron() -> (Vec<DVec3>, Vec<[usize; 3]>) {
    let phi = (1.0 + 5f64.sqrt()) / 2.0;
    let vertices = [
        (-1.0, phi, 0.0),
        (1.0, phi, 0.0),
        (-1.0, -phi, 0.0),
        (1.0, -phi, 0.0),
        (0.0, -1.0, phi),
        (0.0, 1.0, phi),
        (0.0, -1.0, -phi),
        (0.0, 1.0, -phi),
        (phi, 0.0, -1.0),
        (phi, 0.0, 1.0),
        (-phi, 0.0, -1.0),
        (-phi, 0.0, 1.0),
    ]
    .map(|(x, y, z)| DVec3::new(x, y, z).normalize());
    let triangles = vec![
        [0, 11, 5],
        [0, 5, 1],
        [0, 1, 7],
        [0, 7, 10],
        [0, 10, 11],
        [1, 5, 9],
        [5, 11, 4],
        [11, 10, 2],
        [10, 7, 6],
        [7, 1, 8],
        [3, 9, 4],
        [3, 4, 2],
        [3, 2, 6],
        [3, 6, 8],
        [3, 8, 9],
        [4, 9, 5],
        [2, 4, 11],
        [6, 2, 10],
        [8, 6, 7],
        [9, 8, 1],
    ];
    (vertices.to_vec(), triangles)
}

/// Splits each triangle (a, b, c) into four through the edge midpoints pushed to the sphere;
/// midpoints are shared between neighbouring triangles.
fn subdivide(directions: &mut Vec<DVec3>, triangles: &[[usize; 3]]) -> Vec<[usize; 3]> {
    let mut midpoint_of: HashMap<(usize, usize), usize> = HashMap::new();
    let mut midpoint = |a: usize, b: usize, directions: &mut Vec<DVec3>| {
        *midpoint_of.entry((a.min(b), a.max(b))).or_insert_with(|| {
            directions.push(((directions[a] + directions[b]) / 2.0).normalize());
            directions.len() - 1
        })
    };
    let mut finer = Vec::with_capacity(4 * triangles.len());
    for &[a, b, c] in triangles {
        let ab = midpoint(a, b, directions);
        let bc = midpoint(b, c, directions);
        let ca = midpoint(c, a, directions);
        finer.extend([[a, ab, ca], [b, bc, ab], [c, ca, bc], [ab, bc, ca]]);
    }
    finer
}
