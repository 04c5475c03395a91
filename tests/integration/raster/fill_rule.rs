//! The GL tie rule (`fill_rule = "gl"`): a plane whose vertices lie on pixel centres, so that
//! horizontal, vertical and diagonal edges run through centres. Every tie pixel is drawn
//! exactly once (the GL specification's requirement) and by the polygon Mesa's rule gives it
//! to (the top-left rule in GL's window coordinates: the polygon containing the centre nudged
//! right and a little *up* the image), derived here independently of the rasterizer's edge
//! biases; and shadelab's render of such a plane equals llvmpipe's own
//! (`tests/fixtures/mesa/ties-flat.png`) owner for owner.

use crate::common::root;
use shadelab::conventions::Conventions;
use shadelab::raster::{
    FillRule, Interpolation, PolygonIdBuffer, Rasterizer, Span, SpanSink, Target, Vertex,
};
use shadelab::render::{RenderOptions, prepare, render};
use shadelab::scene::PeerScene;
use shadelab::verify::load_png;

/// Per pixel: the polygon drawn there and how often it was drawn.
struct Owners {
    width: usize,
    owner: Vec<u32>,
    count: Vec<u32>,
}

impl SpanSink for Owners {
    fn span(&mut self, span: &Span<'_>) {
        for x in span.x_start..span.x_end {
            let i = span.y as usize * self.width + x as usize;
            self.owner[i] = span.polygon;
            self.count[i] += 1;
        }
    }
}

/// A 4 × 4 grid of cells with corners at pixel centres `2.5 + 4k`, each cell split by a
/// diagonal (alternating), as triangles in pixel coordinates.
fn plane() -> Vec<[(f64, f64); 3]> {
    let p = |i: usize, j: usize| (2.5 + 4.0 * i as f64, 2.5 + 4.0 * j as f64);
    let mut triangles = Vec::new();
    for j in 0..4 {
        for i in 0..4 {
            let (a, b, c, d) = (p(i, j), p(i + 1, j), p(i + 1, j + 1), p(i, j + 1));
            if (i + j) % 2 == 0 {
                triangles.extend([[a, b, c], [a, c, d]]);
            } else {
                triangles.extend([[a, b, d], [b, c, d]]);
            }
        }
    }
    triangles
}

/// Whether the triangle contains `p + (ε, s·ε²)` for an infinitesimal ε > 0 (s = −1: up the
/// image), decided exactly: each edge function's sign is that of `(E(p), ∂E/∂x, s·∂E/∂y)`,
/// the first non-zero.
fn contains_nudged(t: &[(f64, f64); 3], p: (f64, f64), s: f64) -> bool {
    // Twice the signed area: the side every edge function must share.
    let area = (t[1].0 - t[0].0) * (t[2].1 - t[0].1) - (t[1].1 - t[0].1) * (t[2].0 - t[0].0);
    (0..3).all(|k| {
        let (a, b) = (t[k], t[(k + 1) % 3]);
        // E(q) = (b − a) × (q − a)
        let e = (b.0 - a.0) * (p.1 - a.1) - (b.1 - a.1) * (p.0 - a.0);
        let (dx, dy) = (-(b.1 - a.1), b.0 - a.0);
        let sign = [e, dx, s * dy].into_iter().find(|v| *v != 0.0).unwrap_or(0.0);
        sign * area > 0.0
    })
}

fn owners(rule: FillRule) -> Owners {
    let target = Target::new(24, 24).unwrap();
    let mut sink = Owners {
        width: 24,
        owner: vec![PolygonIdBuffer::NONE; 24 * 24],
        count: vec![0; 24 * 24],
    };
    let mut raster = Rasterizer::new(target, Interpolation::ScreenLinear).with_fill_rule(rule);
    for (id, t) in plane().iter().enumerate() {
        let vertices: Vec<Vertex<'_>> = t.iter().map(|&(x, y)| Vertex::new(x, y, 0.5, &[])).collect();
        raster.draw_polygon(&vertices, id as u32, &mut sink).unwrap();
    }
    sink
}

#[test]
fn under_the_gl_rule_every_tie_pixel_of_a_plane_on_pixel_centres_goes_to_the_polygon_above_it() {
    let triangles = plane();
    let (gl, top_left) = (owners(FillRule::Gl), owners(FillRule::TopLeft));
    let mut ties = 0;
    let mut differ = 0;
    for y in 0..24 {
        for x in 0..24 {
            let i = y * 24 + x;
            let centre = (x as f64 + 0.5, y as f64 + 0.5);
            let on_edge = triangles.iter().any(|t| {
                (0..3).any(|k| {
                    let (a, b) = (t[k], t[(k + 1) % 3]);
                    let cross = (b.0 - a.0) * (centre.1 - a.1) - (b.1 - a.1) * (centre.0 - a.0);
                    let within = |u: f64, v: f64, w: f64| u.min(v) <= w && w <= u.max(v);
                    cross == 0.0 && within(a.0, b.0, centre.0) && within(a.1, b.1, centre.1)
                })
            });
            for (owners, s) in [(&gl, -1.0), (&top_left, 1.0)] {
                let expected: Vec<u32> = (0..triangles.len() as u32)
                    .filter(|&id| contains_nudged(&triangles[id as usize], centre, s))
                    .collect();
                assert!(expected.len() <= 1, "({x}, {y}): the nudge lands in one triangle");
                match expected.first() {
                    Some(&id) => {
                        assert_eq!(owners.owner[i], id, "({x}, {y}) rule {s}");
                        assert_eq!(owners.count[i], 1, "({x}, {y}) drawn exactly once");
                    }
                    None => assert_eq!(owners.count[i], 0, "({x}, {y}) drawn by nobody"),
                }
            }
            ties += usize::from(on_edge);
            differ += usize::from(gl.owner[i] != top_left.owner[i]);
        }
    }
    assert!(ties > 100, "the plane has tie pixels: {ties}");
    assert!(differ >= 16, "the rules differ on horizontal edges: {differ}");
}

#[test]
fn shadelab_s_gl_rule_gives_every_pixel_of_llvmpipe_s_tie_plane_to_the_same_polygon() {
    let dir = root().join("tests/fixtures/mesa");
    let peer = PeerScene::load(&dir.join("ties-flat.json")).unwrap();
    let mesa = load_png(&dir.join("ties-flat.png")).unwrap();
    let draw = |c: &Conventions| {
        let mut scene = peer.scene.clone();
        scene.apply_conventions(c);
        let options = RenderOptions::new(peer.model).with_conventions(c);
        let fb = render(&prepare(&scene).unwrap(), &options).unwrap().framebuffer;
        fb.to_canvas()
    };
    let off = |canvas: &shadelab::picture::Canvas| {
        canvas
            .pixels
            .iter()
            .zip(&mesa.pixels)
            .filter(|(a, b)| (0..3).any(|c| a[c].abs_diff(b[c]) > 2))
            .count()
    };
    let gl = draw(&peer.declared);
    assert_eq!(off(&gl), 0, "under gl every pixel is llvmpipe's");
    let mut top_left = peer.declared;
    top_left.set("fill_rule", "top-left").unwrap();
    assert!(
        off(&draw(&top_left)) >= 16,
        "under top-left the horizontal ties go the other way"
    );
}
