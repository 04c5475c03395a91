//! Screen rotation: a triangle's interpolated values do not depend on it, a quad's do.

use super::support::*;
use proptest::prelude::*;
use shadelab::raster::{Interpolation, snap};
use std::f64::consts::{FRAC_PI_4, TAU};

/// The pixel whose centre all shapes here are rotated about.
const PIXEL: (u32, u32) = (32, 32);
const CENTRE: (f64, f64) = (32.5, 32.5);
/// How far snapping the rotated vertices (by ≤ 1/512 pixel) may move a value at the centre.
const SNAP_TOL: f64 = 5e-3;
/// Agreement of two f64 evaluations of the same affine function.
const EXACT_TOL: f64 = 1e-9;

/// The shape's local vertices rotated by `theta` about the centre, with one attribute each.
fn placed(local: &[(f64, f64)], values: &[f64], theta: f64) -> Poly {
    let points = local
        .iter()
        .map(|&(x, y)| transform((x + CENTRE.0, y + CENTRE.1), CENTRE, theta, (0.0, 0.0)));
    let mut poly = Poly::bare(points.collect());
    poly.attributes = values.iter().map(|&v| vec![v]).collect();
    poly
}

/// The value the scanline rasterizer gives the centre pixel.
fn value_at_centre(poly: &Poly) -> f64 {
    let frame = scanline(std::slice::from_ref(poly), Interpolation::ScreenLinear);
    frame.at(PIXEL.0, PIXEL.1).expect("the centre is covered").1[0]
}

/// Barycentric value at `p` of a triangle with values `a`: `Σ λ_i a_i`.
fn barycentric_value(t: &[(f64, f64)], a: &[f64], p: (f64, f64)) -> f64 {
    let cross =
        |o: (f64, f64), u: (f64, f64), v: (f64, f64)| (u.0 - o.0) * (v.1 - o.1) - (u.1 - o.1) * (v.0 - o.0);
    let area = cross(t[0], t[1], t[2]);
    let l = [
        cross(p, t[1], t[2]) / area,
        cross(p, t[2], t[0]) / area,
        cross(p, t[0], t[1]) / area,
    ];
    l[0] * a[0] + l[1] * a[1] + l[2] * a[2]
}

fn square(half: f64) -> [(f64, f64); 4] {
    [(-half, -half), (half, -half), (half, half), (-half, half)]
}

#[test]
fn quad_value_at_its_centre_changes_when_rotated_by_45_degrees_concrete_example() {
    // Value 1 at the top-left corner, 0 elsewhere.
    let values = [1.0, 0.0, 0.0, 0.0];
    let upright = value_at_centre(&placed(&square(8.0), &values, 0.0));
    assert_eq!(upright, 0.25, "axis-aligned: bilinear, the corners' mean");
    // Rotated 45°: the 1 is at the top, the centre row runs between the left and right corners (0).
    let diamond = value_at_centre(&placed(&square(8.0), &values, FRAC_PI_4));
    assert!(diamond.abs() < SNAP_TOL, "rotated 45°: {diamond}");
    // Rotated −45°: the 1 is at the left corner: (1 + 0) / 2.
    let diamond = value_at_centre(&placed(&square(8.0), &values, -FRAC_PI_4));
    assert!((diamond - 0.5).abs() < SNAP_TOL, "rotated −45°: {diamond}");
}

#[test]
fn half_of_that_square_as_a_triangle_keeps_its_value_when_rotated_concrete_example() {
    // Triangle (0, 1, 2) of the square, shifted so its interior point (4, −4) is the centre.
    let values = [1.0, 0.0, 0.0];
    let s = square(8.0);
    let tri: Vec<_> = s[..3].iter().map(|&(x, y)| (x - 4.0, y + 4.0)).collect();
    // The affine function through the corners is (8 − x)/16: 1/4 at x = 4.
    for theta in [0.0, 0.3, FRAC_PI_4, 1.0, 2.0, -FRAC_PI_4] {
        let v = value_at_centre(&placed(&tri, &values, theta));
        assert!((v - 0.25).abs() < SNAP_TOL, "θ = {theta}: {v}");
    }
}

/// A triangle round the origin: angular gaps below π, radii ≥ 8, so the origin is well inside.
fn triangle_round_origin() -> impl Strategy<Value = Vec<(f64, f64)>> {
    (
        0.0..TAU,
        -0.4..0.4f64,
        -0.4..0.4f64,
        prop::array::uniform3(8.0..20.0f64),
    )
        .prop_map(|(phase, j1, j2, r)| {
            let angles = [phase, phase + TAU / 3.0 + j1, phase + 2.0 * TAU / 3.0 + j2];
            (0..3)
                .map(|i| (r[i] * angles[i].cos(), r[i] * angles[i].sin()))
                .collect()
        })
}

proptest! {
    #![proptest_config(config(64))]

    #[test]
    fn triangle_value_at_a_fixed_point_is_invariant_under_screen_rotation(
        local in triangle_round_origin(),
        values in prop::array::uniform3(0.0..1.0f64),
        thetas in prop::array::uniform4(0.0..TAU),
    ) {
        let invariant = barycentric_value(&local, &values, (0.0, 0.0));
        for theta in thetas {
            let poly = placed(&local, &values, theta);
            let got = value_at_centre(&poly);
            // Exactly the barycentric value of the snapped triangle drawn...
            let snapped: Vec<_> = poly.points.iter().map(|p| (snap(p.0), snap(p.1))).collect();
            let exact = barycentric_value(&snapped, &values, CENTRE);
            prop_assert!((got - exact).abs() < EXACT_TOL, "θ = {theta}: {got} vs {exact}");
            // ...which is the unrotated one up to snapping.
            prop_assert!((got - invariant).abs() < SNAP_TOL, "θ = {theta}: {got} vs {invariant}");
        }
    }

    #[test]
    fn quad_value_at_its_centre_changes_by_a_quarter_of_its_twist_when_rotated_45_degrees(
        half in 6.0..20.0f64,
        values in prop::array::uniform4(0.0..1.0f64),
        sign in prop_oneof![Just(1.0f64), Just(-1.0)],
        size in 0.5..1.0f64,
    ) {
        // A non-planar quad: twist a0 − a1 + a2 − a3 = ±size, at least 0.5 in magnitude.
        let mut a = values;
        a[0] = a[1] - a[2] + a[3] + sign * size;
        let twist = sign * size;
        let upright = value_at_centre(&placed(&square(half), &a, 0.0));
        let diamond = value_at_centre(&placed(&square(half), &a, FRAC_PI_4));
        // Upright: bilinear, Σa/4. Rotated 45°: corners 1 and 3 are left/right, (a1 + a3)/2.
        prop_assert!((upright - a.iter().sum::<f64>() / 4.0).abs() < SNAP_TOL);
        prop_assert!((diamond - (a[1] + a[3]) / 2.0).abs() < SNAP_TOL);
        prop_assert!((upright - diamond).abs() >= twist.abs() / 4.0 - SNAP_TOL);
    }
}
