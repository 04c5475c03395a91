//! Triangulation of one polygon by ear clipping on its best-fit plane.
//!
//! In: the corners of a polygon (any count, concave or mildly non-planar, counter-clockwise
//! from the front). Out: `n − 2` triangles as corner numbers `0..n`, counter-clockwise, and
//! (for the scaling regression test) the work done, counted in [`Cost`].
//!
//! Small polygons (at most [`BEST_EAR_CORNERS`] corners) are ear-clipped, each step taking the
//! valid ear whose smallest angle is largest: for a non-planar quad this picks the diagonal
//! giving the better-shaped pair of triangles. Larger ones are triangulated in O(n log n) by
//! monotone decomposition (`mesh::monotone`), so that a concave 100,000-gon takes a fraction
//! of a second; the result is checked to tile the polygon exactly.
//!
//! A polygon that monotone decomposition cannot tile (self-intersecting, or touching itself)
//! is ear-clipped instead, testing for containment only the strictly reflex corners near each
//! ear (a range query on an ordered set of their z-order codes). One with no valid ear clips
//! its most convex corner, so the result always has `n − 2` triangles; after
//! [`MAX_STUCK_PASSES`] such dead ends, or once the tests exceed [`MAX_TESTS_PER_CORNER`] × n,
//! the rest is clipped corner by corner without containment tests, which bounds the time on any
//! input (a random self-intersecting 100,000-gon included): only polygons that have no
//! overlap-free triangulation anyway get there. A degenerate polygon is fanned.

use super::polygon::project_on_plane;
use glam::{DVec2, DVec3};
use std::collections::BTreeSet;

/// Sine of the turn below which a corner counts as reflex (a blocker of ears) in the ear
/// clipping of a large polygon; corners turning less are collinear up to rounding.
pub const COLLINEAR_SINE: f64 = 1e-12;
/// Polygons with at most this many remaining corners clip their best-shaped ear.
pub const BEST_EAR_CORNERS: usize = 32;
/// Full passes around a large polygon that may find no valid ear before containment tests are
/// dropped (the polygon is then self-intersecting: no overlap-free triangulation exists).
pub const MAX_STUCK_PASSES: usize = 8;
/// Ear and point-in-triangle tests per corner a polygon that is not simple may take before
/// containment tests are dropped (simple ones never get to ear clipping).
pub const MAX_TESTS_PER_CORNER: u64 = 10_000;

/// Work done by a triangulation: what the scaling regression test counts.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Cost {
    /// Steps of the monotone decomposition: corners sorted, status comparisons, piece corners.
    pub sweep_steps: u64,
    /// Corners examined as ear candidates.
    pub ear_tests: u64,
    /// Point-in-triangle tests.
    pub point_tests: u64,
}

impl Cost {
    /// All the steps counted.
    pub fn total(self) -> u64 {
        self.sweep_steps + self.ear_tests + self.point_tests
    }
}

/// Triangles (as corner numbers `0..n`) covering the polygon (see the module documentation).
pub fn triangulate(points: &[DVec3]) -> Vec<[usize; 3]> {
    triangulate_counted(points).0
}

/// [`triangulate`] and the work it took.
pub fn triangulate_counted(points: &[DVec3]) -> (Vec<[usize; 3]>, Cost) {
    let mut cost = Cost::default();
    let flat = project_on_plane(points).filter(|f| f.iter().all(|p| p.is_finite()));
    let Some(flat) = flat else {
        let fan = (1..points.len().saturating_sub(1))
            .map(|i| [0, i, i + 1])
            .collect();
        return (fan, cost);
    };
    let mut triangles = Vec::with_capacity(points.len().saturating_sub(2));
    let remaining = if flat.len() > BEST_EAR_CORNERS {
        let (monotone, steps) = super::monotone::triangulate(&flat);
        cost.sweep_steps = steps;
        if let Some(triangles) = monotone {
            return (triangles, cost);
        }
        // not simple: ear clipping, whose dead ends and budget cope with any input
        LargeClipper::new(&flat).run(&mut triangles, &mut cost)
    } else {
        (0..flat.len()).collect()
    };
    clip_best_ears(&flat, remaining, &mut triangles, &mut cost);
    (triangles, cost)
}

/// The best-ear rule on the `remaining` corners, down to the last triangle.
fn clip_best_ears(
    flat: &[DVec2],
    mut remaining: Vec<usize>,
    triangles: &mut Vec<[usize; 3]>,
    cost: &mut Cost,
) {
    while remaining.len() > 3 {
        let k = best_ear(flat, &remaining, cost).unwrap_or_else(|| most_convex_corner(flat, &remaining));
        let m = remaining.len();
        triangles.push([remaining[(k + m - 1) % m], remaining[k], remaining[(k + 1) % m]]);
        remaining.remove(k);
    }
    if remaining.len() == 3 {
        triangles.push([remaining[0], remaining[1], remaining[2]]);
    }
}

/// The corners (prev, this, next) of remaining corner `k`.
fn ear_corners(flat: &[DVec2], remaining: &[usize], k: usize) -> [DVec2; 3] {
    let m = remaining.len();
    [
        flat[remaining[(k + m - 1) % m]],
        flat[remaining[k]],
        flat[remaining[(k + 1) % m]],
    ]
}

fn best_ear(flat: &[DVec2], remaining: &[usize], cost: &mut Cost) -> Option<usize> {
    let mut best: Option<(usize, f64)> = None;
    for k in 0..remaining.len() {
        cost.ear_tests += 1;
        let corners = ear_corners(flat, remaining, k);
        let others = remaining.iter().map(|&i| flat[i]);
        if is_ear(corners, others, cost) {
            let angle = smallest_angle(corners);
            // the last of equally good ears, as Iterator::max_by takes it
            if best.is_none_or(|(_, a)| angle.total_cmp(&a).is_ge()) {
                best = Some((k, angle));
            }
        }
    }
    best.map(|(k, _)| k)
}

/// Whether `(a, b, c)` turns left (b is strictly convex).
fn turns_left([a, b, c]: [DVec2; 3]) -> bool {
    (b - a).perp_dot(c - b) > 0.0
}

/// A valid ear: convex at `b`, and no other corner (a point not equal to a, b or c) inside or
/// on the triangle.
fn is_ear(corners: [DVec2; 3], mut others: impl Iterator<Item = DVec2>, cost: &mut Cost) -> bool {
    if !turns_left(corners) {
        return false;
    }
    let [a, b, c] = corners;
    others.all(|p| {
        cost.point_tests += 1;
        p == a || p == b || p == c || !inside_or_on_triangle(p, a, b, c)
    })
}

fn inside_or_on_triangle(p: DVec2, a: DVec2, b: DVec2, c: DVec2) -> bool {
    // counter-clockwise triangle: p is inside or on it when it is left of (or on) every edge
    (b - a).perp_dot(p - a) >= 0.0 && (c - b).perp_dot(p - b) >= 0.0 && (a - c).perp_dot(p - c) >= 0.0
}

fn smallest_angle([a, b, c]: [DVec2; 3]) -> f64 {
    let angle = |p: DVec2, q: DVec2, r: DVec2| (q - p).angle_to(r - p).abs();
    angle(a, b, c).min(angle(b, c, a)).min(angle(c, a, b))
}

fn most_convex_corner(flat: &[DVec2], remaining: &[usize]) -> usize {
    let turn = |k: usize| {
        let [a, b, c] = ear_corners(flat, remaining, k);
        (b - a).perp_dot(c - b)
    };
    (0..remaining.len())
        .max_by(|&i, &j| turn(i).total_cmp(&turn(j)))
        .unwrap_or(0)
}

/// Ear clipping of a large polygon: the remaining corners as a doubly linked list, and the
/// reflex ones in an ordered set by their z-order (Morton) code, so that the reflex corners
/// that may lie in an ear's triangle are those whose codes fall between the codes of the
/// triangle's bounding-box corners: a range query, not a scan. Only strictly reflex corners
/// block an ear: in a simple polygon, a corner inside an ear's triangle implies a reflex one
/// (the one farthest from the diagonal), so convex and collinear corners need no test, which
/// keeps the set small where long fans are unavoidable (a comb's teeth gone, its gaps in a row).
struct LargeClipper<'a> {
    flat: &'a [DVec2],
    prev: Vec<usize>,
    next: Vec<usize>,
    remaining: usize,
    morton: Morton,
    z: Vec<u64>,
    reflex: BTreeSet<(u64, usize)>,
}

impl<'a> LargeClipper<'a> {
    fn new(flat: &'a [DVec2]) -> Self {
        let n = flat.len();
        let morton = Morton::new(flat);
        let z = flat.iter().map(|&p| morton.code(p)).collect();
        let mut clipper = LargeClipper {
            flat,
            prev: (0..n).map(|i| (i + n - 1) % n).collect(),
            next: (0..n).map(|i| (i + 1) % n).collect(),
            remaining: n,
            morton,
            z,
            reflex: BTreeSet::new(),
        };
        for i in 0..n {
            clipper.update_reflex(i);
        }
        clipper
    }

    fn corners(&self, i: usize) -> [DVec2; 3] {
        [self.flat[self.prev[i]], self.flat[i], self.flat[self.next[i]]]
    }

    /// Puts corner `i` in the reflex set when it turns right by more than rounding (sine
    /// below −[`COLLINEAR_SINE`]), takes it out otherwise.
    fn update_reflex(&mut self, i: usize) {
        let [a, b, c] = self.corners(i);
        let (before, after) = (b - a, c - b);
        let reflex = before.perp_dot(after) < -COLLINEAR_SINE * before.length() * after.length();
        if reflex {
            self.reflex.insert((self.z[i], i));
        } else {
            self.reflex.remove(&(self.z[i], i));
        }
    }

    /// Whether corner `i` is a valid ear: convex, and no reflex corner (other than its ends,
    /// or at their positions) inside or on its triangle.
    fn is_ear(&self, i: usize, cost: &mut Cost) -> bool {
        cost.ear_tests += 1;
        let corners = self.corners(i);
        if !turns_left(corners) {
            return false;
        }
        let [a, b, c] = corners;
        let (lo, hi) = bounds(&corners);
        let ends = [self.prev[i], i, self.next[i]];
        let range = (self.morton.code(lo), 0)..=(self.morton.code(hi), usize::MAX);
        !self.reflex.range(range).any(|&(_, k)| {
            cost.point_tests += 1;
            let p = self.flat[k];
            !ends.contains(&k) && p != a && p != b && p != c && inside_or_on_triangle(p, a, b, c)
        })
    }

    fn clip(&mut self, i: usize, triangles: &mut Vec<[usize; 3]>) {
        let (p, n) = (self.prev[i], self.next[i]);
        triangles.push([p, i, n]);
        self.next[p] = n;
        self.prev[n] = p;
        self.reflex.remove(&(self.z[i], i));
        self.remaining -= 1;
        self.update_reflex(p);
        self.update_reflex(n);
    }

    /// The most convex remaining corner, starting from `start` (a dead end's way out).
    fn most_convex_from(&self, start: usize) -> usize {
        let turn = |i: usize| {
            let [a, b, c] = self.corners(i);
            (b - a).perp_dot(c - b)
        };
        let (mut best, mut i) = (start, self.next[start]);
        while i != start {
            if turn(i) > turn(best) {
                best = i;
            }
            i = self.next[i];
        }
        best
    }

    /// Clips until [`BEST_EAR_CORNERS`] corners remain; returns them in order.
    fn run(mut self, triangles: &mut Vec<[usize; 3]>, cost: &mut Cost) -> Vec<usize> {
        let (mut current, mut stop, mut stuck) = (0, 0, 0);
        let budget = MAX_TESTS_PER_CORNER * self.flat.len() as u64;
        while self.remaining > BEST_EAR_CORNERS {
            let next = self.next[current];
            if stuck >= MAX_STUCK_PASSES || cost.point_tests + cost.ear_tests > budget {
                // self-intersecting: clip corner by corner (convex ones where they come)
                cost.ear_tests += 1;
                let chosen = if turns_left(self.corners(current)) {
                    current
                } else {
                    next
                };
                let after = self.next[self.next[chosen]];
                self.clip(chosen, triangles);
                current = after;
            } else if self.is_ear(current, cost) {
                // go on with the next corner: where the ears are rare (a fan around one
                // corner), the next ear is there, and no lap around the polygon is needed
                self.clip(current, triangles);
                (current, stop) = (next, next);
            } else {
                current = next;
                if current == stop {
                    stuck += 1;
                    let corner = self.most_convex_from(current);
                    let after = self.next[corner];
                    self.clip(corner, triangles);
                    (current, stop) = (after, after);
                }
            }
        }
        let mut order = Vec::with_capacity(self.remaining);
        let mut i = current;
        for _ in 0..self.remaining {
            order.push(i);
            i = self.next[i];
        }
        order
    }
}

fn bounds(points: &[DVec2]) -> (DVec2, DVec2) {
    points
        .iter()
        .fold((DVec2::INFINITY, DVec2::NEG_INFINITY), |(lo, hi), &p| {
            (lo.min(p), hi.max(p))
        })
}

/// Morton (z-order) codes of points on a 2¹⁶ × 2¹⁶ grid over the polygon's bounding box:
/// points close together get close codes, and every point inside a box has a code between
/// those of the box's lower and upper corners.
struct Morton {
    origin: DVec2,
    /// Grid cells per unit length (the same both ways, from the longer side).
    scale: f64,
}

impl Morton {
    const CELLS: f64 = 65535.0;

    fn new(flat: &[DVec2]) -> Self {
        let (lo, hi) = bounds(flat);
        let side = (hi - lo).max_element();
        Morton {
            origin: lo,
            scale: if side > 0.0 { Self::CELLS / side } else { 0.0 },
        }
    }

    fn code(&self, p: DVec2) -> u64 {
        let cell = |v: f64| (v * self.scale).clamp(0.0, Self::CELLS) as u64;
        let q = p - self.origin;
        spread(cell(q.x)) | spread(cell(q.y)) << 1
    }
}

/// The 16 low bits of `v` moved to the even bit positions.
fn spread(v: u64) -> u64 {
    let mut v = v & 0xffff;
    v = (v | v << 8) & 0x00ff_00ff;
    v = (v | v << 4) & 0x0f0f_0f0f;
    v = (v | v << 2) & 0x3333_3333;
    (v | v << 1) & 0x5555_5555
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mesh::polygon::tests::l_shape;
    use crate::mesh::polygon::{newell_vector, polygon_area};
    use std::f64::consts::TAU;

    /// A comb of `teeth` teeth of height 1 along x (concave at every gap), counter-clockwise.
    fn comb(teeth: usize) -> Vec<DVec3> {
        let mut points: Vec<DVec3> = (0..2 * teeth + 1)
            .map(|i| DVec3::new(i as f64, if i % 2 == 0 { 1.0 } else { 0.5 }, 0.0))
            .collect();
        points.extend([DVec3::new(2.0 * teeth as f64, 0.0, 0.0), DVec3::ZERO]);
        points.reverse();
        points
    }

    /// A star of `spikes` spikes: corners alternately on radius 1 and 0.6.
    fn star(spikes: usize) -> Vec<DVec3> {
        (0..2 * spikes)
            .map(|k| {
                let (t, r) = (
                    TAU * k as f64 / (2 * spikes) as f64,
                    if k % 2 == 0 { 1.0 } else { 0.6 },
                );
                DVec3::new(r * t.cos(), r * t.sin(), 0.0)
            })
            .collect()
    }

    /// A double spiral strip: `turns` turns out on one arm and back on the other.
    fn spiral(corners_per_arm: usize) -> Vec<DVec3> {
        let arm = |width: f64| {
            (0..corners_per_arm).map(move |k| {
                let t = 6.0 * TAU * k as f64 / corners_per_arm as f64;
                let r = 1.0 + t + width;
                DVec3::new(r * t.cos(), r * t.sin(), 0.0)
            })
        };
        let mut points: Vec<DVec3> = arm(0.0).collect();
        points.extend(arm(0.5).collect::<Vec<_>>().into_iter().rev());
        points.reverse();
        points
    }

    /// Asserts n − 2 counter-clockwise triangles covering exactly the polygon's area.
    fn assert_covers(points: &[DVec3]) {
        let triangles = triangulate(points);
        assert_eq!(triangles.len(), points.len() - 2);
        let mut sum = 0.0;
        for t in &triangles {
            let n = newell_vector(&t.map(|k| points[k]));
            assert!(n.z >= 0.0, "triangle {t:?} is clockwise");
            sum += n.length() / 2.0;
        }
        let area = polygon_area(points);
        assert!((sum - area).abs() < 1e-9 * area, "{sum} vs {area}");
    }

    /// A rectilinear castle wall of `m` battlements: horizontal edges and equal heights
    /// everywhere, the sweep's degenerate cases.
    fn castle(m: usize) -> Vec<DVec3> {
        let w = 2 * m;
        let height = |j: usize| if j.is_multiple_of(2) { 2.0 } else { 1.0 };
        let mut points = vec![DVec3::ZERO, DVec3::new(w as f64, 0.0, 0.0)];
        for j in (1..=w).rev() {
            points.push(DVec3::new(j as f64, height(j), 0.0));
            points.push(DVec3::new((j - 1) as f64, height(j), 0.0));
        }
        points
    }

    #[test]
    fn triangulation_covers_concave_polygons_small_and_large_with_n_minus_2_counter_clockwise_triangles() {
        assert_covers(&l_shape());
        for points in [
            comb(50),
            comb(5000),
            star(40),
            star(3000),
            spiral(200),
            spiral(3000),
            castle(20),
            castle(2000),
        ] {
            assert_covers(&points);
        }
        // and the large ones by monotone decomposition alone, rotated off the axes too
        let turn = glam::DQuat::from_rotation_z(0.3);
        for points in [castle(2000), comb(3000), spiral(2000)] {
            let rotated: Vec<DVec3> = points.iter().map(|&p| turn * p).collect();
            for p in [points, rotated] {
                let (_, cost) = triangulate_counted(&p);
                assert_eq!((cost.ear_tests, cost.point_tests), (0, 0), "{cost:?}");
                assert_covers(&p);
            }
        }
    }

    #[test]
    fn the_work_of_triangulating_grows_near_linearly_from_n_to_10n() {
        // quadratic ear clipping does 100× the work for 10× the corners; n log n does 12×;
        // this allows 20×
        type Shape = fn(usize) -> Vec<DVec3>;
        let shapes: [(&str, Shape); 3] = [("comb", comb), ("star", star), ("spiral", spiral)];
        for (name, shape) in shapes {
            let (small, large) = (shape(2000), shape(20000));
            let (_, cost_small) = triangulate_counted(&small);
            let (triangles, cost_large) = triangulate_counted(&large);
            let ratio = cost_large.total() as f64 / cost_small.total() as f64;
            assert!(
                ratio < 20.0,
                "{name}: {} → {} corners cost {cost_small:?} → {cost_large:?} (×{ratio:.1})",
                small.len(),
                large.len()
            );
            // simple polygons never need the ear-clipping fallback
            assert_eq!((cost_large.ear_tests, cost_large.point_tests), (0, 0), "{name}");
            assert_eq!(triangles.len(), large.len() - 2);
        }
    }

    /// `n` corners at random in the unit square, in random order: self-intersecting everywhere.
    fn random_polygon(n: usize, seed: u64) -> Vec<DVec3> {
        let mut next = crate::math::xorshift(seed);
        let mut unit = move || (next() >> 11) as f64 / (1u64 << 53) as f64;
        (0..n).map(|_| DVec3::new(unit(), unit(), 0.0)).collect()
    }

    #[test]
    fn a_self_intersecting_polygon_still_gets_n_minus_2_triangles_in_bounded_work() {
        let pentagram: Vec<DVec3> = (0..5)
            .map(|k| {
                let t = TAU * (2 * k) as f64 / 5.0;
                DVec3::new(t.cos(), t.sin(), 0.0)
            })
            .collect();
        assert_eq!(triangulate(&pentagram).len(), 3);
        for n in [1000, 10_000] {
            let points = random_polygon(n, 7);
            let (triangles, cost) = triangulate_counted(&points);
            assert_eq!(triangles.len(), n - 2);
            // the budget, plus the last ear test's walk and the corner-by-corner tail
            let bound = (MAX_TESTS_PER_CORNER + 2) * n as u64;
            assert!(cost.point_tests + cost.ear_tests <= bound, "{n}: {cost:?}");
            assert!(
                cost.ear_tests > 0,
                "a random polygon is not simple: ear clipping takes over"
            );
        }
    }

    #[test]
    fn degenerate_polygons_are_fanned() {
        let line = [DVec3::ZERO, DVec3::X, DVec3::X * 2.0, DVec3::X * 3.0];
        assert_eq!(triangulate(&line), vec![[0, 1, 2], [0, 2, 3]]);
    }
}
