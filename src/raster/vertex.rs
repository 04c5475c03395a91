//! Screen-space vertices: validation and snapping to the subpixel grid.
//!
//! In: [`Vertex`]es as a caller builds them (f64 pixels, depth, `inv_w`, attributes).
//! Out: [`validate`]d vertex lists and [`snap_coord`]ed integer positions in 1/256 pixel.
//! Invariant: a validated vertex has finite values within the limits of the module header,
//! so its snapped coordinates lie within ±2^29 and every product of two coordinate
//! differences fits in an `i64`.

use super::edge::nearest_integer;
use super::{Interpolation, MAX_COORD, MAX_VALUE, MAX_VERTICES, MIN_INV_W, SUBPIXEL_SCALE};
use crate::error::Error;

/// One screen-space vertex of a polygon.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Vertex<'a> {
    /// Column in pixels; the centre of pixel column `i` is at `i + 0.5`.
    pub x: f64,
    /// Row in pixels, growing downwards; the centre of row `j` is at `j + 0.5`.
    pub y: f64,
    /// Depth, nominally in [0, 1]; smaller is nearer. Always interpolated screen-linearly.
    pub depth: f64,
    /// 1/w for perspective-correct interpolation; 1.0 for an orthographic view.
    pub inv_w: f64,
    /// The attributes to interpolate (colour, normal, position, ...).
    pub attributes: &'a [f64],
}

impl<'a> Vertex<'a> {
    /// A vertex with `inv_w = 1` (orthographic).
    pub fn new(x: f64, y: f64, depth: f64, attributes: &'a [f64]) -> Self {
        Vertex {
            x,
            y,
            depth,
            inv_w: 1.0,
            attributes,
        }
    }

    /// The same vertex with the given 1/w.
    pub fn with_inv_w(self, inv_w: f64) -> Self {
        Vertex { inv_w, ..self }
    }
}

/// The coordinate actually rasterized for `v` pixels: `round(v · 256) / 256`.
/// Only meaningful for finite `|v| ≤ MAX_COORD`.
pub fn snap(v: f64) -> f64 {
    (v * SUBPIXEL_SCALE as f64).round() / SUBPIXEL_SCALE as f64
}

/// `v` in integer 1/256-pixel units. Caller guarantees `|v| ≤ MAX_COORD`.
pub(crate) fn snap_coord(v: f64) -> i64 {
    // `round` (half away from zero) without the library call or a saturating cast: the
    // nearest integer, ties to even (|v · 256| ≤ 2^29, so every value here is exact), then a
    // tie the even choice took towards zero stepped away from it.
    let scaled = v * SUBPIXEL_SCALE as f64;
    let (nearest, whole) = nearest_integer(scaled);
    let rest = scaled - whole;
    nearest + i64::from((rest == 0.5) & (scaled > 0.0)) - i64::from((rest == -0.5) & (scaled < 0.0))
}

/// Checks a polygon's vertex list; returns the attribute count. (Inlined: in a band loop
/// compiled for an instruction set, its comparisons are that set's vectors.)
#[inline(always)]
pub(crate) fn validate(vertices: &[Vertex<'_>], mode: Interpolation) -> Result<usize, Error> {
    if !(3..=MAX_VERTICES).contains(&vertices.len()) {
        return Err(Error::input(
            "polygon",
            format!("has {} vertices, expected 3..={MAX_VERTICES}", vertices.len()),
        ));
    }
    let count = vertices[0].attributes.len();
    // (the models' attribute counts, Gouraud's 3 and Phong's 6, as constants: their tests
    // unrolled into a few vector comparisons a vertex, not a loop of one a value)
    let plain = match count {
        3 => vertices.iter().all(|v| plainly_valid_with::<3>(v, mode)),
        6 => vertices.iter().all(|v| plainly_valid_with::<6>(v, mode)),
        _ => vertices.iter().all(|v| plainly_valid(v, count, mode)),
    };
    if plain {
        return Ok(count);
    }
    for (i, v) in vertices.iter().enumerate() {
        check_vertex(i, v, mode)?;
        if v.attributes.len() != count {
            return Err(Error::input(
                format!("polygon.vertex[{i}].attributes"),
                format!(
                    "has {} values, expected {count} like vertex 0",
                    v.attributes.len()
                ),
            ));
        }
    }
    Ok(count)
}

/// [`check_vertex`]'s and the attribute count's tests at once, without naming what fails:
/// the common case (every vertex valid) takes one branch per vertex, not one per value.
/// `true` exactly when both would pass (the tests are the same comparisons).
#[inline(always)]
fn plainly_valid(v: &Vertex<'_>, count: usize, mode: Interpolation) -> bool {
    let attributes = v.attributes.iter().fold(true, |ok, &a| ok & within(a, MAX_VALUE));
    within(v.x, MAX_COORD)
        & within(v.y, MAX_COORD)
        & within(v.depth, MAX_VALUE)
        & inv_w_valid(v.inv_w, mode)
        & attributes
        & (v.attributes.len() == count)
}

/// [`plainly_valid`] for `COUNT` attributes, a constant.
#[inline(always)]
fn plainly_valid_with<const COUNT: usize>(v: &Vertex<'_>, mode: Interpolation) -> bool {
    let Ok(attributes) = <&[f64; COUNT]>::try_from(v.attributes) else {
        return false;
    };
    let attributes = attributes.iter().fold(true, |ok, &a| ok & within(a, MAX_VALUE));
    within(v.x, MAX_COORD)
        & within(v.y, MAX_COORD)
        & within(v.depth, MAX_VALUE)
        & inv_w_valid(v.inv_w, mode)
        & attributes
}

/// `value` is a number within `±limit` (false for NaN; ±∞ exceed every limit).
#[inline(always)]
fn within(value: f64, limit: f64) -> bool {
    value.abs() <= limit
}

/// `inv_w` within ±[`MAX_VALUE`]; in perspective-correct mode also at least [`MIN_INV_W`].
#[inline(always)]
fn inv_w_valid(inv_w: f64, mode: Interpolation) -> bool {
    match mode {
        Interpolation::ScreenLinear => within(inv_w, MAX_VALUE),
        Interpolation::PerspectiveCorrect => (MIN_INV_W..=MAX_VALUE).contains(&inv_w),
    }
}

fn check_vertex(i: usize, v: &Vertex<'_>, mode: Interpolation) -> Result<(), Error> {
    let field = |name: &str| format!("polygon.vertex[{i}].{name}");
    if !within(v.x, MAX_COORD) {
        return Err(Error::number(
            field("x"),
            v.x,
            format!("a finite number within ±{MAX_COORD}"),
        ));
    }
    if !within(v.y, MAX_COORD) {
        return Err(Error::number(
            field("y"),
            v.y,
            format!("a finite number within ±{MAX_COORD}"),
        ));
    }
    if !within(v.depth, MAX_VALUE) {
        return Err(Error::number(
            field("depth"),
            v.depth,
            format!("a finite number within ±{MAX_VALUE}"),
        ));
    }
    check_inv_w(|| field("inv_w"), v.inv_w, mode)?;
    match v.attributes.iter().position(|&a| !within(a, MAX_VALUE)) {
        Some(k) => Err(Error::number(
            field(&format!("attributes[{k}]")),
            v.attributes[k],
            format!("a finite number within ±{MAX_VALUE}"),
        )),
        None => Ok(()),
    }
}

/// `field` names the value in the error (built only on error: this runs per vertex drawn).
fn check_inv_w(field: impl FnOnce() -> String, inv_w: f64, mode: Interpolation) -> Result<(), Error> {
    if inv_w_valid(inv_w, mode) {
        return Ok(());
    }
    let expected = match mode {
        Interpolation::ScreenLinear => format!("a finite number within ±{MAX_VALUE}"),
        Interpolation::PerspectiveCorrect => format!("{MIN_INV_W}..={MAX_VALUE} (1/w of a visible point)"),
    };
    Err(Error::number(field(), inv_w, expected))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn snap_rounds_to_one_256th_pixel() {
        assert_eq!(snap(0.5), 0.5);
        assert_eq!(snap(1.0 / 512.0 + 1e-9), 1.0 / 256.0);
        assert_eq!(snap_coord(1.0), 256);
        assert_eq!(snap_coord(-MAX_COORD), -(1 << 29));
        // Ties away from zero, as f64::round, and everything in between.
        for i in -2000_i32..=2000 {
            let v = f64::from(i) / 1024.0 + [0.0, 1e-12, -1e-12][(i.rem_euclid(3)) as usize];
            assert_eq!(snap_coord(v), (v * 256.0).round() as i64, "{v}");
        }
        let below_half = 0.5 - f64::EPSILON / 2.0;
        assert_eq!(snap_coord(below_half / 256.0), 0);
        assert_eq!(snap_coord(-below_half / 256.0), 0);
        // ties on both sides of even and odd integers, and random values over the whole range
        for k in -6_i32..=6 {
            let tie = (f64::from(k) + 0.5) / 256.0;
            assert_eq!(snap_coord(tie), (tie * 256.0).round() as i64, "tie {tie}");
        }
        let mut next = crate::math::xorshift(0x5EED);
        for _ in 0..100_000 {
            let unit = (next() >> 11) as f64 / (1u64 << 53) as f64;
            let v = (2.0 * unit - 1.0) * MAX_COORD / f64::from(1 << (next() % 22) as u32);
            assert_eq!(snap_coord(v), (v * 256.0).round() as i64, "{v}");
        }
    }

    #[test]
    fn nan_huge_and_mismatched_vertices_are_errors() {
        let a = [0.0];
        let ok = Vertex::new(0.0, 0.0, 0.5, &a);
        let mode = Interpolation::ScreenLinear;
        assert_eq!(validate(&[ok, ok, ok], mode).unwrap(), 1);
        assert!(validate(&[ok, ok], mode).is_err());
        assert!(validate(&[ok; MAX_VERTICES + 1], mode).is_err());
        let nan = Vertex { x: f64::NAN, ..ok };
        assert!(validate(&[ok, nan, ok], mode).is_err());
        let far = Vertex { y: 3e6, ..ok };
        assert!(validate(&[ok, ok, far], mode).is_err());
        let inf_attr = Vertex::new(0.0, 0.0, 0.5, &[f64::INFINITY]);
        assert!(validate(&[ok, ok, inf_attr], mode).is_err());
        let two = Vertex::new(0.0, 0.0, 0.5, &[0.0, 1.0]);
        assert!(validate(&[ok, ok, two], mode).is_err());
    }

    /// Values at and around every limit, the non-finite ones, and ordinary ones.
    fn edge_value() -> impl proptest::strategy::Strategy<Value = f64> {
        use proptest::prelude::*;
        let limits = [0.0, MIN_INV_W, MAX_COORD, MAX_VALUE, f64::MAX, f64::MIN_POSITIVE];
        let near = limits.iter().flat_map(|&l| {
            let (up, down) = (
                f64::from_bits(l.to_bits() + 1),
                f64::from_bits(l.to_bits().max(1) - 1),
            );
            [l, up, down, -l, -up, -down]
        });
        let special = [f64::NAN, f64::INFINITY, f64::NEG_INFINITY, 0.5, -3.0];
        let listed: Vec<f64> = near.chain(special).collect();
        prop_oneof![proptest::sample::select(listed), -1e7..1e7_f64]
    }

    proptest::proptest! {
        #![proptest_config(crate::testing::config(2000))]

        #[test]
        fn the_one_branch_vertex_tests_pass_exactly_the_vertices_the_named_checks_pass(
            values in proptest::collection::vec(edge_value(), 6),
            attributes in proptest::collection::vec(edge_value(), 0..8),
            count in 0_usize..8,
            perspective in proptest::bool::ANY,
        ) {
            let mode = if perspective {
                Interpolation::PerspectiveCorrect
            } else {
                Interpolation::ScreenLinear
            };
            let v = Vertex::new(values[0], values[1], values[2], &attributes).with_inv_w(values[3]);
            let named = check_vertex(0, &v, mode).is_ok() && attributes.len() == count;
            proptest::prop_assert_eq!(plainly_valid(&v, count, mode), named, "{:?}", v);
            // the forms for a constant count (Gouraud's 3, Phong's 6)
            let constant = match count {
                3 => Some(plainly_valid_with::<3>(&v, mode)),
                6 => Some(plainly_valid_with::<6>(&v, mode)),
                _ => None,
            };
            if let Some(constant) = constant {
                proptest::prop_assert_eq!(constant, named, "{:?} with {} attributes", v, count);
            }
        }
    }

    #[test]
    fn inv_w_must_be_positive_only_in_perspective_mode() {
        let v = Vertex::new(0.0, 0.0, 0.5, &[]).with_inv_w(0.0);
        assert!(validate(&[v, v, v], Interpolation::ScreenLinear).is_ok());
        assert!(validate(&[v, v, v], Interpolation::PerspectiveCorrect).is_err());
        // the limits themselves, the doubles just past them, and the non-numbers
        let (linear, perspective) = (Interpolation::ScreenLinear, Interpolation::PerspectiveCorrect);
        assert!(inv_w_valid(MIN_INV_W, perspective) && inv_w_valid(MAX_VALUE, perspective));
        assert!(!inv_w_valid(MIN_INV_W.next_down(), perspective));
        assert!(!inv_w_valid(MAX_VALUE.next_up(), perspective));
        assert!(inv_w_valid(-MAX_VALUE, linear) && !inv_w_valid(-MAX_VALUE.next_up(), linear));
        for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            assert!(
                !inv_w_valid(bad, linear) && !inv_w_valid(bad, perspective),
                "{bad}"
            );
        }
    }
}
