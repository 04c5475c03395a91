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
