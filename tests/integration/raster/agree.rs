//! The scanline rasterizer against the independent barycentric one.

use super::support::*;
use proptest::prelude::*;
use shadelab::raster::{Interpolation, TRIANGLE_SETUP_AGREEMENT, TriangleSetup};

/// Tolerance of the f64 agreement between the two rasterizers.
const AGREE_TOL: f64 = 1e-9;

fn agree(tri: &Poly, mode: Interpolation) -> Result<(), TestCaseError> {
    let (s, b) = (
        scanline(std::slice::from_ref(tri), mode),
        barycentric(std::slice::from_ref(tri), mode),
    );
    let worst = max_difference(&s, &b);
    prop_assert!(worst.is_some(), "coverage differs for {tri:?}");
    prop_assert!(
        worst.unwrap() <= AGREE_TOL,
        "values differ by {:?} for {tri:?}",
        worst
    );
    Ok(())
}

/// The two triangle set-ups: the same coverage, values within the stated agreement (the
/// values here are at most 4 in magnitude: attributes in ±1, depth in [0, 1], `inv_w` ≤ 4).
fn setups_agree(tri: &Poly, mode: Interpolation) -> Result<(), TestCaseError> {
    let edges = scanline_with(std::slice::from_ref(tri), mode, TriangleSetup::Edges);
    let barycentric = scanline_with(std::slice::from_ref(tri), mode, TriangleSetup::Barycentric);
    let worst = max_difference(&edges, &barycentric);
    prop_assert!(worst.is_some(), "coverage differs for {tri:?}");
    prop_assert!(
        worst.unwrap() <= 4.0 * TRIANGLE_SETUP_AGREEMENT,
        "values differ by {worst:?} for {tri:?}"
    );
    Ok(())
}

/// Triangles with the third vertex near the first edge's line (slivers, down to 0.0005 of
/// the edge's length away), scaled down to subpixel size, one attribute per vertex.
fn thin_triangles() -> impl Strategy<Value = Poly> {
    let offset = || (-40.0..40.0f64, -40.0..40.0f64);
    let scale = prop_oneof![Just(1.0f64), Just(0.05), Just(0.004)];
    let thin = prop_oneof![Just(1.0f64), Just(0.01), Just(0.0005)];
    let attributes = prop::array::uniform3(-1.0..1.0f64);
    ((coord(), coord()), offset(), scale, thin, offset(), attributes).prop_map(
        |(base, d1, scale, thin, d2, a)| {
            let p1 = (base.0 + scale * d1.0, base.1 + scale * d1.1);
            let mid = (
                base.0 + scale * (d1.0 * 0.5 + thin * d2.0),
                base.1 + scale * (d1.1 * 0.5 + thin * d2.1),
            );
            let mut tri = Poly::bare(vec![base, p1, mid]);
            tri.attributes = a.iter().map(|&v| vec![v]).collect();
            tri
        },
    )
}

proptest! {
    #![proptest_config(config(128))]

    #[test]
    fn the_two_triangle_setups_cover_the_same_pixels_with_values_within_the_bound(
        tri in triangle(3),
    ) {
        setups_agree(&tri, Interpolation::ScreenLinear)?;
        setups_agree(&tri, Interpolation::PerspectiveCorrect)?;
    }

    #[test]
    fn the_two_triangle_setups_agree_on_thin_and_tiny_triangles(
        tri in thin_triangles(),
    ) {
        setups_agree(&tri, Interpolation::ScreenLinear)?;
        setups_agree(&tri, Interpolation::PerspectiveCorrect)?;
    }

    #[test]
    fn scanline_and_barycentric_agree_on_random_triangles(tri in triangle(3)) {
        agree(&tri, Interpolation::ScreenLinear)?;
    }

    #[test]
    fn scanline_and_barycentric_agree_on_random_triangles_perspective_correct(tri in triangle(3)) {
        agree(&tri, Interpolation::PerspectiveCorrect)?;
    }

    #[test]
    fn scanline_and_barycentric_agree_on_thin_and_tiny_triangles(
        tri in thin_triangles(),
    ) {
        agree(&tri, Interpolation::ScreenLinear)?;
    }

    #[test]
    fn polygon_coverage_equals_the_union_of_its_barycentric_fan(points in convex_points(10)) {
        let poly = Poly::bare(points);
        let whole = scanline(std::slice::from_ref(&poly), Interpolation::ScreenLinear);
        let parts = barycentric(&fan(&poly), Interpolation::ScreenLinear);
        prop_assert_eq!(&whole.count, &parts.count);
    }
}

#[test]
fn measured_max_disagreement_on_many_random_triangles_is_far_below_tolerance() {
    // Deterministic sweep (a linear congruential generator) to report a figure.
    let mut state: u64 = 0x9E37_79B9_7F4A_7C15;
    let mut next = move || {
        state = state
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        (state >> 11) as f64 / (1u64 << 53) as f64
    };
    let mut worst: f64 = 0.0;
    for _ in 0..300 {
        let points = (0..3)
            .map(|_| (next() * 80.0 - 8.0, next() * 80.0 - 8.0))
            .collect();
        let mut tri = Poly::bare(points);
        tri.depth = (0..3).map(|_| next()).collect();
        tri.inv_w = (0..3).map(|_| 0.1 + 4.0 * next()).collect();
        tri.attributes = (0..3)
            .map(|_| vec![next() * 2.0 - 1.0, next() * 2.0 - 1.0])
            .collect();
        for mode in [Interpolation::ScreenLinear, Interpolation::PerspectiveCorrect] {
            let s = scanline(std::slice::from_ref(&tri), mode);
            let b = barycentric(std::slice::from_ref(&tri), mode);
            worst = worst.max(max_difference(&s, &b).expect("same coverage"));
        }
    }
    eprintln!("max |scanline − barycentric| over 300 random triangles, both modes: {worst:e}");
    assert!(worst <= AGREE_TOL);
}
