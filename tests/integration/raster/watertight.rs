//! Watertightness: meshes that tile a region cover every pixel centre in it exactly once.

use super::support::*;
use proptest::prelude::*;
use shadelab::raster::{Interpolation, Shape, polygon_shape};

/// Pixel centres closer than this to the tiled rectangle's outline are not judged (the
/// outline's vertices move by up to 1/512 pixel when snapped), plus the rounding to the grid.
const OUTLINE_MARGIN: f64 = 0.05;

/// A jittered `nx × ny` grid over a `w × h` rectangle, rotated and shifted on screen.
#[derive(Clone, Debug)]
struct Grid {
    nx: usize,
    ny: usize,
    w: f64,
    h: f64,
    theta: f64,
    shift: (f64, f64),
    /// Screen positions rounded to multiples of this (0: not rounded).
    quantum: f64,
    points: Vec<(f64, f64)>,
}

impl Grid {
    fn at(&self, i: usize, j: usize) -> (f64, f64) {
        self.points[j * (self.nx + 1) + i]
    }

    fn quads(&self) -> Vec<[(f64, f64); 4]> {
        let cells = (0..self.ny).flat_map(|j| (0..self.nx).map(move |i| (i, j)));
        cells
            .map(|(i, j)| {
                [
                    self.at(i, j),
                    self.at(i + 1, j),
                    self.at(i + 1, j + 1),
                    self.at(i, j + 1),
                ]
            })
            .collect()
    }

    /// The pixel centre in the rectangle's own frame (origin at its centre).
    fn local(&self, x: u32, y: u32) -> (f64, f64) {
        let c = (
            f64::from(x) + 0.5 - self.shift.0,
            f64::from(y) + 0.5 - self.shift.1,
        );
        let centre = (SIZE as f64 / 2.0, SIZE as f64 / 2.0);
        transform(c, centre, -self.theta, (-centre.0, -centre.1))
    }
}

fn grid() -> impl Strategy<Value = Grid> {
    // Jitter ≤ 0.1 cell plus rounding ≤ 0.25 px (≤ 0.044 of a cell ≥ 5.7 px) keeps every
    // cell convex and every triangle the right way round (the bound is 1/6 of a cell).
    let params = (
        3..=7usize,
        3..=7usize,
        0.0..std::f64::consts::TAU,
        (0.0..1.0f64, 0.0..1.0f64),
    );
    (params, prop_oneof![Just(0.0), Just(0.25), Just(0.5)]).prop_flat_map(
        |((nx, ny, theta, shift), quantum)| {
            let n = (nx + 1) * (ny + 1);
            prop::collection::vec((-0.1..0.1f64, -0.1..0.1f64), n).prop_map(move |jitter| {
                let (w, h) = (40.0, 36.0);
                let centre = SIZE as f64 / 2.0;
                let points = (0..n)
                    .map(|k| {
                        let (i, j) = (k % (nx + 1), k / (nx + 1));
                        // Interior vertices jitter; outline vertices stay on the outline.
                        let jx = if i == 0 || i == nx { 0.0 } else { jitter[k].0 };
                        let jy = if j == 0 || j == ny { 0.0 } else { jitter[k].1 };
                        let local = (
                            (i as f64 + jx) * w / nx as f64 - w / 2.0,
                            (j as f64 + jy) * h / ny as f64 - h / 2.0,
                        );
                        let p = transform(
                            (local.0 + centre, local.1 + centre),
                            (centre, centre),
                            theta,
                            shift,
                        );
                        quantize(p, quantum)
                    })
                    .collect();
                Grid {
                    nx,
                    ny,
                    w,
                    h,
                    theta,
                    shift,
                    quantum,
                    points,
                }
            })
        },
    )
}

/// Every centre inside the rectangle covered once, outside never, and none twice.
fn check_tiling(grid: &Grid, frame: &Frame) -> Result<(), TestCaseError> {
    for y in 0..SIZE {
        for x in 0..SIZE {
            let count = frame.count[(y * SIZE + x) as usize];
            let (lx, ly) = grid.local(x, y);
            let inside = (grid.w / 2.0 - lx.abs()).min(grid.h / 2.0 - ly.abs());
            let margin = OUTLINE_MARGIN + grid.quantum;
            prop_assert!(count <= 1, "pixel ({x}, {y}) drawn {count} times");
            if inside > margin {
                prop_assert_eq!(count, 1, "gap at pixel ({}, {})", x, y);
            } else if inside < -margin {
                prop_assert_eq!(count, 0, "pixel ({}, {}) outside drawn", x, y);
            }
        }
    }
    Ok(())
}

proptest! {
    #![proptest_config(config(64))]

    #[test]
    fn jittered_grid_of_triangles_covers_each_centre_exactly_once(
        grid in grid(),
        diagonals in prop::collection::vec(any::<bool>(), 49),
    ) {
        let tris: Vec<Poly> = grid
            .quads()
            .iter()
            .zip(diagonals.iter().cycle())
            .flat_map(|(q, &d)| {
                let (a, b) = if d { ([0, 1, 2], [0, 2, 3]) } else { ([0, 1, 3], [1, 2, 3]) };
                [a, b].map(|t| Poly::bare(t.iter().map(|&i| q[i]).collect()))
            })
            .collect();
        check_tiling(&grid, &scanline(&tris, Interpolation::ScreenLinear))?;
        check_tiling(&grid, &barycentric(&tris, Interpolation::ScreenLinear))?;
    }

    #[test]
    fn jittered_grid_of_quads_covers_each_centre_exactly_once(grid in grid()) {
        let quads: Vec<Poly> = grid.quads().iter().map(|q| Poly::bare(q.to_vec())).collect();
        check_tiling(&grid, &scanline(&quads, Interpolation::ScreenLinear))?;
    }

    #[test]
    fn triangle_fan_round_an_interior_point_covers_exactly_the_polygon(
        points in convex_points(10),
        weights in prop::collection::vec(0.05..1.0f64, 10),
        theta in 0.0..std::f64::consts::TAU,
        shift in (0.0..1.0f64, 0.0..1.0f64),
        q in quantum(),
    ) {
        let centre = (SIZE as f64 / 2.0, SIZE as f64 / 2.0);
        let points: Vec<_> = points.iter().map(|&p| quantize(transform(p, centre, theta, shift), q)).collect();
        let total: f64 = weights[..points.len()].iter().sum();
        let hub = points.iter().zip(&weights).fold((0.0, 0.0), |acc, (p, w)| {
            (acc.0 + p.0 * w / total, acc.1 + p.1 * w / total)
        });
        let hub = quantize(hub, q);
        let n = points.len();
        // Rounding may dent the polygon or push the hub out of it: not a tiling then.
        prop_assume!(polygon_shape(&Poly::bare(points.clone()).vertices()).is_ok_and(|s| matches!(s, Shape::Convex(_))));
        prop_assume!(strictly_inside(hub, &points));
        let fan: Vec<Poly> = (0..n).map(|i| Poly::bare(vec![hub, points[i], points[(i + 1) % n]])).collect();
        let whole = scanline(&[Poly::bare(points)], Interpolation::ScreenLinear);
        let parts = scanline(&fan, Interpolation::ScreenLinear);
        prop_assert!(parts.count.iter().all(|&c| c <= 1), "a centre drawn twice");
        prop_assert_eq!(&parts.count, &whole.count);
    }
}

/// `p` strictly inside the convex polygon (either winding): all edge cross products of one sign.
fn strictly_inside(p: (f64, f64), poly: &[(f64, f64)]) -> bool {
    let n = poly.len();
    let sides: Vec<f64> = (0..n)
        .map(|i| {
            let (a, b) = (poly[i], poly[(i + 1) % n]);
            (b.0 - a.0) * (p.1 - a.1) - (b.1 - a.1) * (p.0 - a.0)
        })
        .collect();
    sides.iter().all(|&s| s > 0.0) || sides.iter().all(|&s| s < 0.0)
}
