//! Hand-made cases for the scanline rasterizer: the top-left rule, windings, clipping.

use super::*;
use std::collections::BTreeMap;

fn target(w: u32, h: u32) -> Target {
    Target::new(w, h).unwrap()
}

/// Every covered pixel with the id of the polygon and its first attribute.
fn draw(polygons: &[(&[(f64, f64)], u32)], size: u32) -> BTreeMap<(u32, u32), Vec<(u32, f64)>> {
    let mut raster = Rasterizer::new(target(size, size), Interpolation::ScreenLinear);
    let mut covered: BTreeMap<(u32, u32), Vec<(u32, f64)>> = BTreeMap::new();
    let mut attributes = [0.0];
    for &(points, id) in polygons {
        let xs: Vec<[f64; 1]> = points.iter().map(|p| [p.0]).collect();
        let vs: Vec<Vertex<'_>> = points
            .iter()
            .zip(&xs)
            .map(|(p, a)| Vertex::new(p.0, p.1, 0.5, a))
            .collect();
        let mut sink = |s: &Span<'_>| {
            for p in s.pixels() {
                s.attributes_at(p.i, &mut attributes);
                covered
                    .entry((p.x, p.y))
                    .or_default()
                    .push((s.polygon, attributes[0]));
            }
        };
        raster.draw_polygon(&vs, id, &mut sink).unwrap();
    }
    covered
}

fn pixels(covered: &BTreeMap<(u32, u32), Vec<(u32, f64)>>) -> Vec<(u32, u32)> {
    covered.keys().copied().collect()
}

#[test]
fn centre_on_left_and_top_edges_is_drawn_on_right_and_bottom_edges_not() {
    // Edges through the centres of columns 1 and 3 and rows 1 and 3.
    let square = [(1.5, 1.5), (3.5, 1.5), (3.5, 3.5), (1.5, 3.5)];
    let covered = draw(&[(&square, 0)], 8);
    assert_eq!(pixels(&covered), [(1, 1), (1, 2), (2, 1), (2, 2)]);
}

#[test]
fn both_windings_cover_the_same_pixels() {
    let cw = [(1.5, 1.5), (6.5, 2.5), (2.5, 6.5)];
    let ccw = [(1.5, 1.5), (2.5, 6.5), (6.5, 2.5)];
    assert_eq!(pixels(&draw(&[(&cw, 0)], 8)), pixels(&draw(&[(&ccw, 0)], 8)));
}

#[test]
fn centres_on_a_shared_diagonal_go_to_the_triangle_whose_left_edge_it_is() {
    // The diagonal runs through the centres (i + 0.5, i + 0.5).
    let upper_right = [(0.5, 0.5), (4.5, 0.5), (4.5, 4.5)];
    let lower_left = [(0.5, 0.5), (4.5, 4.5), (0.5, 4.5)];
    let covered = draw(&[(&upper_right, 1), (&lower_left, 2)], 8);
    for i in 0..4 {
        assert_eq!(covered[&(i, i)].len(), 1);
        assert_eq!(
            covered[&(i, i)][0].0,
            1,
            "diagonal centre {i} belongs to the upper-right triangle"
        );
    }
    assert!(covered.values().all(|ids| ids.len() == 1), "no pixel drawn twice");
    assert_eq!(
        covered.len(),
        16,
        "the 4×4 block of centres inside [0.5, 4.5]² minus bottom/right edges"
    );
}

#[test]
fn horizontal_top_edge_through_centres_is_drawn_bottom_edge_is_not() {
    let top = [(0.0, 2.5), (4.0, 2.5), (2.0, 5.0)];
    let covered = draw(&[(&top, 0)], 8);
    assert!(covered.keys().any(|&(_, y)| y == 2), "row 2 lies on the top edge");
    let bottom = [(2.0, 0.0), (4.0, 2.5), (0.0, 2.5)];
    let covered = draw(&[(&bottom, 0)], 8);
    assert!(
        covered.keys().all(|&(_, y)| y < 2),
        "row 2 lies on the bottom edge"
    );
}

#[test]
fn apex_exactly_on_a_centre_is_not_drawn() {
    // The apex (2.5, 0.5) is on a left and a right edge: the right edge excludes it.
    let tri = [(2.5, 0.5), (4.5, 2.5), (0.5, 2.5)];
    let covered = draw(&[(&tri, 0)], 8);
    assert!(!covered.contains_key(&(2, 0)));
    assert_eq!(pixels(&covered), [(1, 1), (2, 1)]);
}

#[test]
fn span_attributes_follow_the_left_and_right_edges() {
    // Attribute = x at every vertex: it must read back as the pixel centre's x.
    let covered = draw(&[(&[(0.0, 0.0), (8.0, 0.0), (8.0, 8.0), (0.0, 8.0)], 0)], 8);
    for (&(x, _), hits) in &covered {
        assert!((hits[0].1 - (f64::from(x) + 0.5)).abs() < 1e-12);
    }
}

#[test]
fn polygon_far_off_screen_is_clipped_without_overflow() {
    let huge = [(-1e6, -1e6), (1e6, -1e6), (1e6, 1e6), (-1e6, 1e6)];
    let covered = draw(&[(&huge, 0)], 4);
    assert_eq!(covered.len(), 16);
    let off = [(-2e6, -2e6), (-1e6, -2e6), (-2e6, -1e6)];
    assert!(draw(&[(&off, 0)], 4).is_empty());
}

#[test]
fn degenerate_polygon_draws_nothing_and_says_so() {
    let mut raster = Rasterizer::new(target(4, 4), Interpolation::ScreenLinear);
    let vs = [(0.0, 0.0), (2.0, 2.0), (4.0, 4.0)].map(|(x, y)| Vertex::new(x, y, 0.0, &[]));
    let mut count = 0;
    let drawn = raster
        .draw_polygon(&vs, 0, &mut |_: &Span<'_>| count += 1)
        .unwrap();
    assert_eq!((drawn, count), (Drawn::NOTHING, 0));
}

#[test]
fn concave_polygon_is_an_error() {
    let mut raster = Rasterizer::new(target(4, 4), Interpolation::ScreenLinear);
    let vs = [(0.0, 0.0), (4.0, 0.0), (1.0, 1.0), (0.0, 4.0)].map(|(x, y)| Vertex::new(x, y, 0.0, &[]));
    assert!(raster.draw_polygon(&vs, 0, &mut |_: &Span<'_>| {}).is_err());
}

/// Every span of a triangle drawn with `setup` on `target`: row, columns, and the values
/// (depth, `inv_w`, attributes) at its first and last pixel centre.
fn spans_of(target: Target, vertices: &[Vertex<'_>], setup: TriangleSetup) -> Vec<(u32, u32, u32, Vec<f64>)> {
    let mut raster = Rasterizer::new(target, Interpolation::PerspectiveCorrect).with_triangle_setup(setup);
    let mut spans = Vec::new();
    let mut sink = |s: &Span<'_>| {
        let mut values = Vec::new();
        for i in [0, s.len() - 1] {
            let mut a = vec![0.0; s.attribute_count()];
            s.attributes_at(i, &mut a);
            values.extend([s.depth_at(i), s.inv_w_at(i)]);
            values.extend(a);
        }
        spans.push((s.y, s.x_start, s.x_end, values));
    };
    raster.draw_polygon(vertices, 0, &mut sink).unwrap();
    spans
}

#[test]
fn barycentric_triangle_setup_agrees_with_the_edges_on_the_largest_target() {
    // Triangles of every size on a 16384² target (vertices also far outside it), values
    // up to 10³: the same spans, values within TRIANGLE_SETUP_AGREEMENT relative to the
    // largest vertex value; the worst ratio found is printed.
    let target = target(crate::raster::MAX_TARGET_SIZE, crate::raster::MAX_TARGET_SIZE);
    let side = f64::from(crate::raster::MAX_TARGET_SIZE);
    let mut next = crate::math::xorshift(0xD1B5_4A32_D192_ED03);
    let mut uniform =
        move |low: f64, high: f64| low + (high - low) * (next() >> 11) as f64 / (1u64 << 53) as f64;
    let mut worst: f64 = 0.0;
    for case in 0..300 {
        let reach = [2.0, 40.0, 2000.0, 3.0 * side][case % 4];
        let centre = (uniform(0.0, side), uniform(0.0, side));
        let scale = [1.0, 1e3][case % 2];
        let values: Vec<[f64; 3]> = (0..3).map(|_| [0; 3].map(|_| uniform(-scale, scale))).collect();
        let vertices: Vec<Vertex<'_>> = values
            .iter()
            .map(|a| {
                let (x, y) = (
                    centre.0 + uniform(-reach, reach),
                    centre.1 + uniform(-reach, reach),
                );
                Vertex::new(x, y, uniform(0.0, 1.0), a).with_inv_w(uniform(0.1, 4.0))
            })
            .collect();
        let edges = spans_of(target, &vertices, TriangleSetup::Edges);
        let barycentric = spans_of(target, &vertices, TriangleSetup::Barycentric);
        assert_eq!(edges.len(), barycentric.len(), "case {case}");
        let magnitude = values.iter().flatten().fold(4.0_f64, |m, v| m.max(v.abs()));
        for (e, b) in edges.iter().zip(&barycentric) {
            assert_eq!((e.0, e.1, e.2), (b.0, b.1, b.2), "case {case}: coverage");
            for (u, v) in e.3.iter().zip(&b.3) {
                let ratio = (u - v).abs() / magnitude;
                worst = worst.max(ratio);
                assert!(
                    ratio <= crate::raster::TRIANGLE_SETUP_AGREEMENT,
                    "case {case}: {u} vs {v}"
                );
            }
        }
    }
    println!("worst relative difference of the two triangle set-ups: {worst:.3e}");
}

/// A span as a sink sees it: row, columns, and every start value and step.
type Seen = (u32, u32, u32, Vec<f64>, Vec<f64>);

/// A question [`SpanSink::hides`] is asked: row, columns, depth and its step.
type Question = (u32, u32, u32, f64, f64);

fn seen(s: &Span<'_>) -> Seen {
    (s.y, s.x_start, s.x_end, s.start.to_vec(), s.step.to_vec())
}

/// A sink that hides the spans `hide` picks (by row and first column), and notes what it
/// was asked (row, columns, depth and its step) and handed.
struct Hiding<F: Fn(u32, u32) -> bool> {
    hide: F,
    asked: std::cell::RefCell<Vec<Question>>,
    handed: Vec<Seen>,
}

impl<F: Fn(u32, u32) -> bool> SpanSink for Hiding<F> {
    fn span(&mut self, span: &Span<'_>) {
        self.handed.push(seen(span));
    }

    fn hides(&self, y: u32, (x_start, x_end): (u32, u32), (z0, dz): (f64, f64)) -> bool {
        self.asked.borrow_mut().push((y, x_start, x_end, z0, dz));
        (self.hide)(y, x_start)
    }

    fn may_hide(&self) -> bool {
        true
    }
}

#[test]
fn a_sink_is_asked_with_each_spans_own_depth_and_handed_exactly_the_spans_it_does_not_hide() {
    // Triangles (both set-ups) and convex polygons of 4–7 corners, perspective-correct, on a
    // 64² target: the questions are the spans a sink that hides nothing is handed (rows,
    // columns, depth and its step to the bit), and the spans handed are those not hidden,
    // with every value equal.
    let mut next = crate::math::xorshift(0x005E_ED0F_5A11);
    let mut uniform =
        move |low: f64, high: f64| low + (high - low) * (next() >> 11) as f64 / (1u64 << 53) as f64;
    let (mut hidden, mut handed) = (0, 0);
    for case in 0..400 {
        let corners = 3 + case % 5;
        let (cx, cy, r) = (uniform(-8.0, 72.0), uniform(-8.0, 72.0), uniform(0.5, 40.0));
        let turn = uniform(0.0, std::f64::consts::TAU);
        let values: Vec<[f64; 4]> = (0..corners).map(|_| [0; 4].map(|_| uniform(-5.0, 5.0))).collect();
        let vertices: Vec<Vertex<'_>> = (0..corners)
            .map(|i| {
                let angle = turn + std::f64::consts::TAU * i as f64 / corners as f64;
                let (x, y) = (cx + r * angle.cos(), cy + r * 0.7 * angle.sin());
                Vertex::new(x, y, uniform(0.0, 1.0), &values[i]).with_inv_w(uniform(0.2, 3.0))
            })
            .collect();
        for setup in [TriangleSetup::Barycentric, TriangleSetup::Edges] {
            let raster = || {
                Rasterizer::new(target(64, 64), Interpolation::PerspectiveCorrect).with_triangle_setup(setup)
            };
            let mut all = Vec::new();
            raster()
                .draw_polygon(&vertices, 0, &mut |s: &Span<'_>| all.push(seen(s)))
                .unwrap();
            let mut sink = Hiding {
                hide: |y: u32, x: u32| (y * 7 + x * 3 + case as u32).is_multiple_of(3),
                asked: Default::default(),
                handed: Vec::new(),
            };
            raster().draw_polygon(&vertices, 0, &mut sink).unwrap();
            let asked = sink.asked.take();
            let questions: Vec<_> = all
                .iter()
                .map(|s| (s.0, s.1, s.2, s.3[DEPTH], s.4[DEPTH]))
                .collect();
            let bits = |q: &Vec<Question>| {
                q.iter()
                    .map(|&(y, a, b, z, d)| (y, a, b, z.to_bits(), d.to_bits()))
                    .collect::<Vec<_>>()
            };
            assert_eq!(
                bits(&asked),
                bits(&questions),
                "case {case} {setup:?}: the questions"
            );
            let kept: Vec<Seen> = all.into_iter().filter(|s| !(sink.hide)(s.0, s.1)).collect();
            hidden += asked.len() - kept.len();
            handed += kept.len();
            assert_eq!(sink.handed, kept, "case {case} {setup:?}: the spans handed");
        }
    }
    assert!(hidden > 1000 && handed > 2000, "{hidden} hidden, {handed} handed");
}
