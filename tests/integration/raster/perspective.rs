//! Perspective-correct interpolation: equal to screen-linear when every `inv_w` is equal, and
//! equal to the analytic ray–plane answer when they differ.

use super::support::*;
use proptest::prelude::*;
use shadelab::raster::{Interpolation, snap};

/// Agreement of two f64 evaluations of the same quantity, relative to its size.
const TOL: f64 = 1e-9;
/// Focal length and principal point of the test camera, in pixels.
const FOCAL: f64 = 40.0;
const PRINCIPAL: f64 = SIZE as f64 / 2.0;

proptest! {
    #![proptest_config(config(96))]

    #[test]
    fn perspective_correct_with_equal_inv_w_equals_screen_linear(mut tri in triangle(3), w in 0.05..20.0f64) {
        tri.inv_w = vec![w; 3];
        let linear = scanline(std::slice::from_ref(&tri), Interpolation::ScreenLinear);
        let perspective = scanline(std::slice::from_ref(&tri), Interpolation::PerspectiveCorrect);
        let worst = max_difference(&linear, &perspective);
        prop_assert!(worst.is_some_and(|d| d < TOL), "{worst:?}");
    }

    #[test]
    fn perspective_correct_matches_the_analytic_ray_plane_intersection(
        camera in prop::array::uniform3((-1.0..1.0f64, -1.0..1.0f64, 1.0..10.0f64)),
    ) {
        let scene = Projected::new(camera);
        prop_assume!(scene.is_some(), "the camera sees the triangle");
        let scene = scene.unwrap();
        let frame = scanline(std::slice::from_ref(&scene.poly), Interpolation::PerspectiveCorrect);
        for (x, y) in frame.covered() {
            let (depth, a) = frame.at(x, y).unwrap();
            let p = scene.surface_point(f64::from(x) + 0.5, f64::from(y) + 0.5);
            for k in 0..3 {
                prop_assert!((a[k] - p[k]).abs() <= TOL * (1.0 + p[k].abs()), "({x}, {y}) axis {k}: {} vs {}", a[k], p[k]);
            }
            // depth = 1 − 1/Z is affine in 1/Z, hence screen-linear.
            let d = 1.0 - 1.0 / p[2];
            prop_assert!((depth - d).abs() <= TOL, "({x}, {y}) depth {depth} vs {d}");
        }
    }
}

/// A camera-space triangle projected by a pinhole camera at the origin looking down +z,
/// with its vertices moved so that they project exactly onto their snapped screen positions.
struct Projected {
    poly: Poly,
    /// Camera-space vertices after the move.
    p: [[f64; 3]; 3],
}

impl Projected {
    /// `None` for a triangle seen nearly edge-on (ill-conditioned) or nearly invisible.
    fn new(camera: [(f64, f64, f64); 3]) -> Option<Self> {
        // (X, Y, Z) given as (X/Z, Y/Z, Z): screen x = c + f X/Z, y = c + f Y/Z.
        let screen = camera.map(|(u, v, _)| (snap(PRINCIPAL + FOCAL * u), snap(PRINCIPAL + FOCAL * v)));
        let p: [[f64; 3]; 3] = [0, 1, 2].map(|i| {
            let z = camera[i].2;
            [
                z * (screen[i].0 - PRINCIPAL) / FOCAL,
                z * (screen[i].1 - PRINCIPAL) / FOCAL,
                z,
            ]
        });
        let n = cross(sub(p[1], p[0]), sub(p[2], p[0]));
        let centroid = [0, 1, 2].map(|k| (p[0][k] + p[1][k] + p[2][k]) / 3.0);
        let grazing = dot(n, centroid).abs() / (norm(n) * norm(centroid));
        let area = ((screen[1].0 - screen[0].0) * (screen[2].1 - screen[0].1)
            - (screen[1].1 - screen[0].1) * (screen[2].0 - screen[0].0))
            .abs();
        if grazing < 0.05 || area < 4.0 {
            return None;
        }
        let mut poly = Poly::bare(screen.to_vec());
        poly.inv_w = p.iter().map(|q| 1.0 / q[2]).collect();
        poly.depth = p.iter().map(|q| 1.0 - 1.0 / q[2]).collect();
        poly.attributes = p.iter().map(|q| q.to_vec()).collect();
        Some(Projected { poly, p })
    }

    /// The camera-space point of the triangle's plane seen through screen point `(x, y)`:
    /// the ray `t d`, `d = ((x − c)/f, (y − c)/f, 1)`, meets `n · (q − p0) = 0` at `t = n·p0 / n·d`.
    fn surface_point(&self, x: f64, y: f64) -> [f64; 3] {
        let d = [(x - PRINCIPAL) / FOCAL, (y - PRINCIPAL) / FOCAL, 1.0];
        let n = cross(sub(self.p[1], self.p[0]), sub(self.p[2], self.p[0]));
        let t = dot(n, self.p[0]) / dot(n, d);
        d.map(|c| t * c)
    }
}

fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

fn norm(a: [f64; 3]) -> f64 {
    dot(a, a).sqrt()
}
