//! Hostile input: degenerate, subpixel, huge, non-finite, concave, bad targets.

use super::support::*;
use proptest::prelude::*;
use shadelab::raster::{
    BarycentricRasterizer, Interpolation, MAX_COORD, MAX_TARGET_SIZE, MAX_VERTICES, Rasterizer, Shape, Span,
    Target, Vertex, polygon_shape,
};

fn draw(vs: &[Vertex<'_>]) -> Result<Frame, shadelab::Error> {
    let mut raster = Rasterizer::new(target(), Interpolation::PerspectiveCorrect);
    let mut frame = Frame::new(vs[0].attributes.len());
    raster.draw_polygon(vs, 0, &mut frame)?;
    Ok(frame)
}

fn at(x: f64, y: f64) -> Vertex<'static> {
    Vertex::new(x, y, 0.5, &[1.0])
}

#[test]
fn zero_area_collinear_and_coincident_polygons_draw_nothing() {
    let cases: [&[Vertex<'_>]; 4] = [
        &[at(1.5, 1.5), at(10.5, 10.5), at(20.5, 20.5)],
        &[at(7.0, 7.0), at(7.0, 7.0), at(7.0, 7.0)],
        &[at(0.0, 5.5), at(30.0, 5.5), at(60.0, 5.5), at(10.0, 5.5)],
        // Collinear only after snapping to 1/256 pixel.
        &[at(3.0, 3.0), at(40.0, 3.0), at(20.0, 3.001)],
    ];
    for vs in cases {
        assert_eq!(draw(vs).unwrap().pixel_count(), 0, "{vs:?}");
        assert_eq!(polygon_shape(vs).unwrap(), Shape::Degenerate);
    }
}

#[test]
fn subpixel_triangle_between_centres_draws_nothing_and_one_round_a_centre_draws_it() {
    let between = [at(3.6, 3.6), at(3.9, 3.6), at(3.6, 3.9)];
    assert_eq!(draw(&between).unwrap().pixel_count(), 0);
    let around = [at(3.4, 3.4), at(3.6, 3.45), at(3.5, 3.6)];
    let frame = draw(&around).unwrap();
    assert_eq!(frame.covered().collect::<Vec<_>>(), [(3, 3)]);
    assert_eq!(frame.at(3, 3).unwrap().1, [1.0]);
}

#[test]
fn polygon_a_million_pixels_off_screen_clips_to_the_target() {
    let a = [[0.0], [1.0], [2.0]];
    let vs = [(-1e6, -1e6), (1e6, -1e6), (0.0, 1e6)];
    let vs: Vec<_> = (0..3)
        .map(|i| Vertex::new(vs[i].0, vs[i].1, 0.5, &a[i]))
        .collect();
    let frame = draw(&vs).unwrap();
    assert_eq!(frame.pixel_count(), (SIZE * SIZE) as usize);
    assert!(frame.attributes.iter().all(|v| v.is_finite()));
    let tri = Poly {
        points: vs.iter().map(|v| (v.x, v.y)).collect(),
        depth: vec![0.5; 3],
        inv_w: vec![1.0; 3],
        attributes: a.iter().map(|v| v.to_vec()).collect(),
    };
    let (s, b) = (
        scanline(std::slice::from_ref(&tri), Interpolation::ScreenLinear),
        barycentric(&[tri], Interpolation::ScreenLinear),
    );
    assert!(max_difference(&s, &b).unwrap() < 1e-9);
}

#[test]
fn non_finite_or_out_of_range_numbers_are_errors() {
    let ok = at(1.0, 1.0);
    let bad = [
        Vertex { x: f64::NAN, ..ok },
        Vertex {
            y: f64::INFINITY,
            ..ok
        },
        Vertex {
            x: MAX_COORD * 1.01,
            ..ok
        },
        Vertex {
            depth: f64::NAN,
            ..ok
        },
        Vertex {
            inv_w: f64::NAN,
            ..ok
        },
        Vertex { inv_w: 0.0, ..ok },
        Vertex { inv_w: -1.0, ..ok },
        Vertex::new(1.0, 1.0, 0.5, &[f64::NAN]),
    ];
    for v in bad {
        assert!(draw(&[ok, at(9.0, 1.0), v]).is_err(), "{v:?}");
        let mut bary = BarycentricRasterizer::new(target(), Interpolation::PerspectiveCorrect);
        assert!(bary.draw_triangle(&[ok, at(9.0, 1.0), v], |_, _| {}).is_err());
    }
}

#[test]
fn concave_self_intersecting_and_wrongly_sized_polygons_are_errors() {
    let concave = [at(0.0, 0.0), at(20.0, 0.0), at(5.0, 5.0), at(0.0, 20.0)];
    assert!(draw(&concave).is_err());
    let bowtie = [at(0.0, 0.0), at(20.0, 20.0), at(20.0, 0.0), at(0.0, 20.0)];
    assert!(draw(&bowtie).is_err());
    assert!(draw(&[at(0.0, 0.0), at(20.0, 0.0)]).is_err());
    assert!(draw(&vec![at(0.0, 0.0); MAX_VERTICES + 1]).is_err());
    let mismatched = [
        at(0.0, 0.0),
        at(20.0, 0.0),
        Vertex::new(0.0, 20.0, 0.5, &[1.0, 2.0]),
    ];
    assert!(draw(&mismatched).is_err());
}

#[test]
fn extreme_but_valid_values_stay_finite_in_both_modes() {
    use shadelab::raster::{MAX_VALUE, MIN_INV_W};
    let a = [[MAX_VALUE, -MAX_VALUE], [-MAX_VALUE, MAX_VALUE], [MAX_VALUE, 0.0]];
    let w = [MIN_INV_W, MAX_VALUE, 1.0];
    let p = [(-1e6, -3.0), (1e6, 20.0), (0.3, 1e6)];
    let vs: Vec<_> = (0..3)
        .map(|i| Vertex::new(p[i].0, p[i].1, MAX_VALUE, &a[i]).with_inv_w(w[i]))
        .collect();
    for mode in [Interpolation::ScreenLinear, Interpolation::PerspectiveCorrect] {
        let mut raster = Rasterizer::new(target(), mode);
        let mut frame = Frame::new(2);
        raster.draw_polygon(&vs, 0, &mut frame).unwrap();
        assert!(frame.pixel_count() > 0);
        for (x, y) in frame.covered() {
            let (d, v) = frame.at(x, y).unwrap();
            assert!(
                d.is_finite() && v.iter().all(|v| v.is_finite()),
                "{mode:?} ({x}, {y}): {d} {v:?}"
            );
        }
    }
}

#[test]
fn target_of_size_zero_or_over_the_limit_is_an_error() {
    assert!(Target::new(0, 0).is_err());
    assert!(Target::new(1, MAX_TARGET_SIZE + 1).is_err());
    assert!(Target::new(MAX_TARGET_SIZE, MAX_TARGET_SIZE).is_ok());
}

#[test]
fn one_pixel_target_draws_its_only_centre() {
    let mut raster = Rasterizer::new(Target::new(1, 1).unwrap(), Interpolation::ScreenLinear);
    let mut spans = Vec::new();
    let vs = [at(-5.0, -5.0), at(5.0, -5.0), at(0.0, 5.0)];
    raster
        .draw_polygon(&vs, 9, &mut |s: &Span<'_>| {
            spans.push((s.y, s.x_start, s.x_end, s.polygon))
        })
        .unwrap();
    assert_eq!(spans, [(0, 0, 1, 9)]);
}

proptest! {
    #![proptest_config(config(128))]

    #[test]
    fn arbitrary_polygons_never_panic_and_never_produce_nan(
        points in prop::collection::vec(
            (prop_oneof![coord(), -3e6..3e6f64, Just(f64::NAN)], prop_oneof![coord(), -3e6..3e6f64]),
            1..10,
        ),
        values in prop::collection::vec(-1e3..1e3f64, 10),
        inv_w in prop::collection::vec(prop_oneof![0.01..10.0f64, Just(0.0), Just(1e-300)], 10),
    ) {
        let attrs: Vec<[f64; 1]> = values.iter().map(|&v| [v]).collect();
        let vs: Vec<_> = points
            .iter()
            .enumerate()
            .map(|(i, p)| Vertex::new(p.0, p.1, 0.5, &attrs[i]).with_inv_w(inv_w[i]))
            .collect();
        for mode in [Interpolation::ScreenLinear, Interpolation::PerspectiveCorrect] {
            let mut raster = Rasterizer::new(target(), mode);
            let mut frame = Frame::new(1);
            if raster.draw_polygon(&vs, 0, &mut frame).is_ok() {
                for (x, y) in frame.covered() {
                    let (d, a) = frame.at(x, y).unwrap();
                    prop_assert!(d.is_finite() && a[0].is_finite());
                }
            }
        }
    }
}
