//! Attributes that are affine functions of screen position come out exactly.

use super::support::*;
use proptest::prelude::*;
use shadelab::raster::{Interpolation, snap};

/// Agreement of two f64 evaluations of the same affine function (values up to ~200).
const EXACT_TOL: f64 = 1e-9;

/// `c0 + c1 x + c2 y`.
fn affine(c: [f64; 3], (x, y): (f64, f64)) -> f64 {
    c[0] + c[1] * x + c[2] * y
}

/// The polygon with attributes (and depth) affine in the *snapped* vertex positions.
fn with_affine_values(points: Vec<(f64, f64)>, fs: &[[f64; 3]], depth: [f64; 3]) -> Poly {
    let mut poly = Poly::bare(points);
    let snapped: Vec<_> = poly.points.iter().map(|p| (snap(p.0), snap(p.1))).collect();
    poly.attributes = snapped
        .iter()
        .map(|&p| fs.iter().map(|&c| affine(c, p)).collect())
        .collect();
    poly.depth = snapped.iter().map(|&p| affine(depth, p)).collect();
    poly
}

fn check(poly: &Poly, fs: &[[f64; 3]], depth: [f64; 3], mode: Interpolation) -> Result<(), TestCaseError> {
    let frame = scanline(std::slice::from_ref(poly), mode);
    prop_assert!(frame.pixel_count() > 0);
    for (x, y) in frame.covered() {
        let c = (f64::from(x) + 0.5, f64::from(y) + 0.5);
        let (d, a) = frame.at(x, y).unwrap();
        prop_assert!((d - affine(depth, c)).abs() < EXACT_TOL, "depth at ({x}, {y})");
        for (k, &f) in fs.iter().enumerate() {
            prop_assert!(
                (a[k] - affine(f, c)).abs() < EXACT_TOL,
                "attribute {k} at ({x}, {y})"
            );
        }
    }
    Ok(())
}

fn coefficients() -> impl Strategy<Value = [f64; 3]> {
    (-10.0..10.0f64, -2.0..2.0f64, -2.0..2.0f64).prop_map(|(a, b, c)| [a, b, c])
}

proptest! {
    #![proptest_config(config(96))]

    #[test]
    fn affine_attributes_are_reproduced_exactly_on_random_convex_polygons(
        points in convex_points(12),
        fs in prop::array::uniform3(coefficients()),
        depth in (0.0..0.5f64, -0.005..0.005f64, -0.005..0.005f64),
    ) {
        let depth = [depth.0, depth.1, depth.2];
        let poly = with_affine_values(points, &fs, depth);
        check(&poly, &fs, depth, Interpolation::ScreenLinear)?;
        check(&poly, &fs, depth, Interpolation::PerspectiveCorrect)?;
    }

    #[test]
    fn affine_attributes_are_reproduced_exactly_on_random_triangles(
        tri in triangle(0),
        fs in prop::array::uniform3(coefficients()),
    ) {
        let poly = with_affine_values(tri.points, &fs, [0.5, 0.0, 0.0]);
        let frame = scanline(std::slice::from_ref(&poly), Interpolation::ScreenLinear);
        if frame.pixel_count() > 0 {
            check(&poly, &fs, [0.5, 0.0, 0.0], Interpolation::ScreenLinear)?;
        }
    }
}

#[test]
fn ghost_vertex_with_the_edge_value_changes_nothing() {
    // The lecture's T-junction fix: a vertex on an edge carrying the interpolated value.
    let f = [[1.0, 0.25, -0.5]];
    let square = vec![(4.0, 4.0), (40.0, 4.0), (40.0, 40.0), (4.0, 40.0)];
    let mut with_ghost = square.clone();
    with_ghost.insert(1, (22.0, 4.0));
    let plain = scanline(
        &[with_affine_values(square, &f, [0.5, 0.0, 0.0])],
        Interpolation::ScreenLinear,
    );
    let ghost = scanline(
        &[with_affine_values(with_ghost, &f, [0.5, 0.0, 0.0])],
        Interpolation::ScreenLinear,
    );
    assert_eq!(plain.count, ghost.count);
    assert!(max_difference(&plain, &ghost).unwrap() < EXACT_TOL);
}
