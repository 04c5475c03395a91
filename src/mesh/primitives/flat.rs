//! Flat pieces: the floor plane and the corrugated (zig-zag) strip.
//!
//! In: sizes and counts.
//! Out: [`Primitive::floor_plane`]: `size × size` in the plane y = 0, centred at the origin,
//! `divisions × divisions` quads facing +Y (exact normal +Y everywhere).
//! [`Primitive::corrugated`]: the lecture's "unrepresentative averaged normals" figure: a strip
//! along x of `ridges` ridges, each an up slope and a down slope (quads `pitch/2` wide and
//! `depth` deep along z, rising `height`), so every vertex shared by two slopes has the
//! averaged normal +Y — with any of the three weightings — although no face is horizontal.
//! Only the two end columns, on a single slope, differ. Its surface is [`Surface::Faceted`].

use super::{Primitive, Surface, assemble, check_count, check_size, check_vertex_count};
use crate::error::Result;
use glam::DVec3;

impl Primitive {
    /// A square floor of `divisions²` quads.
    pub fn floor_plane(size: f64, divisions: usize) -> Result<Primitive> {
        check_size("plane size", size)?;
        check_count("plane divisions", divisions, 1)?;
        check_vertex_count("floor plane", (divisions as u128 + 1).pow(2))?;
        let n = divisions;
        let at = |i: usize| -size / 2.0 + size * i as f64 / n as f64;
        let positions = (0..=n)
            .flat_map(|i| (0..=n).map(move |j| DVec3::new(at(i), 0.0, at(j))))
            .collect();
        let index = |i: usize, j: usize| i * (n + 1) + j;
        // (x0, z0), (x0, z1), (x1, z1), (x1, z0) is counter-clockwise seen from +Y
        let polygons = (0..n)
            .flat_map(|i| {
                (0..n).map(move |j| vec![index(i, j), index(i, j + 1), index(i + 1, j + 1), index(i + 1, j)])
            })
            .collect();
        let surface = Surface::Plane {
            point: DVec3::ZERO,
            normal: DVec3::Y,
        };
        assemble(
            positions,
            polygons,
            surface,
            Some(vec![DVec3::Y; (n + 1) * (n + 1)]),
        )
    }

    /// A zig-zag strip of `ridges` ridges, `2·ridges` quads, centred on x = 0.
    pub fn corrugated(ridges: usize, pitch: f64, height: f64, depth: f64) -> Result<Primitive> {
        check_count("corrugated ridges", ridges, 1)?;
        check_size("corrugated pitch", pitch)?;
        check_size("corrugated height", height)?;
        check_size("corrugated depth", depth)?;
        check_vertex_count("corrugated strip", 2 * (2 * ridges as u128 + 1))?;
        let columns = 2 * ridges + 1;
        let x = |i: usize| (i as f64 - ridges as f64) * pitch / 2.0;
        // column i: a valley (y = 0) when i is even, a ridge (y = height) when odd
        let y = |i: usize| if i.is_multiple_of(2) { 0.0 } else { height };
        let positions = (0..columns)
            .flat_map(|i| {
                [
                    DVec3::new(x(i), y(i), -depth / 2.0),
                    DVec3::new(x(i), y(i), depth / 2.0),
                ]
            })
            .collect();
        let polygons = (0..columns - 1)
            .map(|i| vec![2 * i, 2 * i + 1, 2 * i + 3, 2 * i + 2])
            .collect();
        assemble(positions, polygons, Surface::Faceted, None)
    }
}
