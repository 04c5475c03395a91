//! The analyses and the artefacts they prove: Mach bands (flat's C0 breaks that stay visible
//! as the tessellation grows, Gouraud's C1 kinks, Phong's smaller ones), Gouraud's missed and
//! oversized highlights, T-vertex seams and both fixes, unrepresentative averaged normals.
//! Renders are small (≤ 192 pixels a side) and proptest case counts modest.

use glam::DVec3;
use proptest::prelude::*;
use shadelab::analysis::highlights::{FOUND_FRACTION, ObjectIds, highlights};
use shadelab::analysis::mach_bands::{Adjacency, Axis, BreakKind, Dog, WEBER_FRACTION, mach_bands};
use shadelab::analysis::normals::{UNREPRESENTATIVE_DEGREES, unrepresentative_normals};
use shadelab::analysis::t_junctions::{SEAM_TOLERANCE, seam};
use shadelab::framebuffer::Framebuffer;
use shadelab::illum::{Material, Viewer, shade};
use shadelab::math::Rgb;
use shadelab::mesh::{Mesh, T_JUNCTION_TOLERANCE, TJunction, load_obj};
use shadelab::projection::{Projector, Viewport};
use shadelab::raster::Interpolation;
use shadelab::render::{Prepared, RenderOptions, prepare, reference, render};
use shadelab::scene::Scene;
use shadelab::shading::ShadingModel;

use crate::common::config;

fn scene(text: &str) -> Prepared {
    prepare(&Scene::parse("test.toml", text).unwrap()).unwrap()
}

fn draw(p: &Prepared, model: ShadingModel) -> Framebuffer {
    render(p, &RenderOptions::new(model)).unwrap().framebuffer
}

/// With back faces culled: at a closed mesh's silhouette a back face seen edge-on is not
/// convex on screen, and the renderer draws it as a fan under one polygon id, so its profile
/// is only piecewise linear there.
fn draw_culled(p: &Prepared, model: ShadingModel) -> Framebuffer {
    let options = RenderOptions {
        cull_back_faces: true,
        ..RenderOptions::new(model)
    };
    render(p, &options).unwrap().framebuffer
}

use crate::common::meshes;

/// A UV sphere (`slices` × `slices / 2`) filling a square orthographic view, turned by
/// `rotate` (degrees), lit by one directional light; `ka = 0` so every lit face differs.
fn sphere(slices: u32, size: u32, rotate: [f64; 3], light: [f64; 3], ks: f64) -> Prepared {
    let shape = format!(
        "primitive = \"uv_sphere\"\nslices = {slices}\nstacks = {}",
        slices / 2
    );
    lit_shape(&shape, size, rotate, light, ks)
}

/// An icosphere (all triangles: never split on screen, so Gouraud is linear along every
/// row and column inside each polygon), otherwise as [`sphere`].
fn icosphere(level: u32, size: u32, rotate: [f64; 3], light: [f64; 3], ks: f64) -> Prepared {
    lit_shape(
        &format!("primitive = \"icosphere\"\nlevel = {level}"),
        size,
        rotate,
        light,
        ks,
    )
}

fn lit_shape(shape: &str, size: u32, rotate: [f64; 3], light: [f64; 3], ks: f64) -> Prepared {
    scene(&format!(
        r#"
[image]
width = {size}
height = {size}
[camera]
eye = [0.0, 0.0, 5.0]
target = [0.0, 0.0, 0.0]
projection = "orthographic"
height = 2.2
viewer = "infinite"
[lighting]
ambient = 0.0
[[lights]]
direction = [{}, {}, {}]
[materials.m]
ka = 0.0
kd = 0.8
ks = {ks}
n = 40
[[objects]]
{shape}
rotate = [{}, {}, {}]
material = "m"
"#,
        light[0], light[1], light[2], rotate[0], rotate[1], rotate[2]
    ))
}

/// The same scene with every material specular only (`k_a = k_d = 0`).
fn specular_only(p: Prepared) -> Prepared {
    shadelab::analysis::highlights::specular_only(&p).unwrap()
}

fn rotation() -> impl Strategy<Value = [f64; 3]> {
    [0.0..360.0f64, 0.0..360.0f64, 0.0..360.0f64]
}

mod mach_bands {
    use super::*;

    /// Levels tried (slices; stacks are half) and the finest at which the median C0 break of
    /// a head-lit flat sphere still has a Weber contrast above the threshold.
    const LEVELS: [u32; 5] = [8, 16, 32, 64, 128];
    const STILL_VISIBLE_UP_TO: u32 = 64;

    #[test]
    fn flat_sphere_breaks_c0_at_every_edge_a_scanline_crosses_and_stays_visible_up_to_64_slices() {
        let mut medians = Vec::new();
        for slices in LEVELS {
            let p = sphere(slices, 192, [17.0, 29.0, 5.0], [0.0, 0.0, 1.0], 0.0);
            let report = mach_bands(
                &draw(&p, ShadingModel::Flat),
                &Adjacency::of_prepared(&p),
                &Dog::STANDARD,
            );
            let rows = report.rows;
            assert!(
                rows.measured > 400,
                "{slices} slices: only {} crossings measured",
                rows.measured
            );
            assert_eq!(
                rows.c0, rows.measured,
                "{slices} slices: every crossing is a C0 break"
            );
            let contrast = rows.median_c0_contrast;
            if slices <= STILL_VISIBLE_UP_TO {
                assert!(
                    contrast > WEBER_FRACTION,
                    "{slices} slices: contrast {contrast} fell below the threshold"
                );
            } else {
                assert!(
                    contrast < WEBER_FRACTION,
                    "{slices} slices: {contrast} still visible; update the stated level"
                );
            }
            medians.push(rows.median_jump);
        }
        assert!(
            medians.windows(2).all(|w| w[1] < w[0]),
            "the breaks shrink as the count grows: {medians:?}"
        );
    }

    proptest! {
        #![proptest_config(config(12))]

        #[test]
        fn flat_breaks_c0_at_every_crossing_whatever_the_sphere_s_orientation(
            rotate in rotation(), slices in prop::sample::select(vec![8u32, 12, 16]),
        ) {
            let p = sphere(slices, 96, rotate, [0.0, 0.0, 1.0], 0.0);
            let report = mach_bands(&draw(&p, ShadingModel::Flat), &Adjacency::of_prepared(&p), &Dog::STANDARD);
            prop_assert!(report.rows.measured > 20);
            prop_assert_eq!(report.rows.c0, report.rows.measured);
        }

        #[test]
        fn gouraud_has_no_c0_break_but_c1_breaks_and_phong_kinks_less_on_a_triangle_mesh(
            rotate in rotation(),
            light in [-0.6..0.6f64, -0.6..0.6f64],
            level in 1u32..=2,
        ) {
            let p = icosphere(level, 96, rotate, [light[0], light[1], 1.0], 0.5);
            let adjacency = Adjacency::of_prepared(&p);
            let gouraud = mach_bands(&draw_culled(&p, ShadingModel::Gouraud), &adjacency, &Dog::STANDARD);
            let phong = mach_bands(&draw_culled(&p, ShadingModel::Phong), &adjacency, &Dog::STANDARD);
            let rows = |r: &shadelab::analysis::mach_bands::MachBandReport| {
                r.breaks.iter().filter(|b| b.axis == Axis::Row).copied().collect::<Vec<_>>()
            };
            let g = rows(&gouraud);
            prop_assert!(g.iter().all(|b| b.jump.abs() < 1e-9), "largest Gouraud jump {}", gouraud.rows.max_jump);
            prop_assert!(gouraud.columns.max_jump < 1e-9, "largest Gouraud jump along columns {}", gouraud.columns.max_jump);
            prop_assert!(g.iter().filter(|b| b.kind == BreakKind::C1).count() * 2 > g.len());
            prop_assert!(
                phong.rows.median_kink < gouraud.rows.median_kink,
                "Phong {} vs Gouraud {}", phong.rows.median_kink, gouraud.rows.median_kink
            );
        }
    }

    #[test]
    fn a_gouraud_kink_is_seen_as_a_band_that_is_not_in_the_luminance() {
        // The default scene's Gouraud sphere: piecewise linear rows, yet the centre–surround
        // model predicts visible bands at some kinks, where the luminance has no extremum.
        let mut s = Scene::default_scene();
        (s.width, s.height) = (160, 120);
        let p = prepare(&s).unwrap();
        let report = mach_bands(
            &draw(&p, ShadingModel::Gouraud),
            &Adjacency::of_prepared(&p),
            &Dog::STANDARD,
        );
        assert_eq!(report.rows.c0, 0);
        let banded = report
            .breaks
            .iter()
            .filter(|b| b.kind == BreakKind::C1 && b.band.is_some_and(|band| band.is_visible()))
            .count();
        assert!(banded > 0, "{:?}", report.rows);
    }
}

mod highlights {
    use super::*;

    /// One large quad (the plane primitive, 1 division, 4 × 4) seen and lit so that the mirror
    /// point is `m`: the eye at `m + d`, the light at `m + s·(−d_x, d_y, −d_z)`.
    fn mirror_scene(m: (f64, f64), d: [f64; 3], s: f64) -> Prepared {
        let (eye, light) = (
            [m.0 + d[0], d[1], m.1 + d[2]],
            [m.0 - s * d[0], s * d[1], m.1 - s * d[2]],
        );
        specular_only(scene(&format!(
            r#"
[image]
width = 96
height = 72
[camera]
eye = [{}, {}, {}]
target = [{}, 0.0, {}]
fov_y = 50
viewer = "local"
[[lights]]
type = "point"
position = [{}, {}, {}]
[materials.m]
ks = 1.0
n = 80
[[objects]]
primitive = "plane"
divisions = 1
size = 4.0
material = "m"
"#,
            eye[0], eye[1], eye[2], m.0, m.1, light[0], light[1], light[2]
        )))
    }

    /// Gouraud (screen-linear, the lecture's) and Phong with `interpolation` against the reference.
    fn mirror_report(
        p: &Prepared,
        interpolation: Interpolation,
    ) -> shadelab::analysis::highlights::HighlightReport {
        let options = RenderOptions {
            interpolation,
            ..RenderOptions::new(ShadingModel::Phong)
        };
        let phong = render(p, &options).unwrap().framebuffer;
        highlights(
            &draw(p, ShadingModel::Gouraud),
            &phong,
            &reference(p).unwrap(),
            &ObjectIds::of_prepared(p),
        )
        .unwrap()
    }

    #[test]
    fn screen_linear_interpolation_under_perspective_moves_phong_s_highlight_and_perspective_correct_puts_it_back()
     {
        // The eye low over a large quad (a case proptest found): the screen-linear position at
        // the pixel where the mirror point is seen is far from the mirror point, so the
        // highlight slides to the image's edge and its peak there is a third of the reference's.
        let p = mirror_scene((0.0, -0.8335), [0.0, 2.0, 1.5379], 0.7);
        let quad = |i| {
            mirror_report(&p, i)
                .polygons
                .into_iter()
                .find(|q| q.polygon == 0)
                .unwrap()
        };
        let linear = quad(Interpolation::ScreenLinear);
        assert!(linear.reference_inside && !linear.phong_found, "{linear:?}");
        assert!(linear.phong_offset > 20.0, "{linear:?}");
        assert!(linear.phong_peak < 0.5 * linear.reference_peak, "{linear:?}");
        let correct = quad(Interpolation::PerspectiveCorrect);
        assert!(correct.phong_found && correct.phong_offset <= 1.0, "{correct:?}");
    }

    proptest! {
        #![proptest_config(config(16))]

        /// Phong is rendered perspective-correct here: on a flat quad with equal normals it
        /// can differ from the reference only through the interpolated position, and
        /// screen-linear interpolation under perspective moves that (the test above).
        #[test]
        fn with_the_mirror_point_inside_a_large_polygon_perspective_correct_phong_finds_the_highlight_and_gouraud_misses_it(
            m in (-1.0..1.0f64, -1.0..1.0f64),
            d in [-1.0..1.0f64, 2.0..4.0f64, 1.0..3.0f64],
            s in 0.7..1.5f64,
        ) {
            let p = mirror_scene(m, d, s);
            let report = mirror_report(&p, Interpolation::PerspectiveCorrect);
            let quad = report.polygons.iter().find(|q| q.polygon == 0).expect("the quad is listed");
            prop_assert!(quad.reference_inside, "{quad:?}");
            prop_assert!(quad.phong_found, "Phong {} vs reference {} (within {FOUND_FRACTION})", quad.phong_peak, quad.reference_peak);
            prop_assert!(quad.phong_offset <= 1.5, "{quad:?}");
            prop_assert!(quad.miss, "{quad:?}");
        }

        #[test]
        fn gouraud_never_finds_a_highlight_inside_a_polygon_brighter_than_its_brightest_vertex(
            rotate in rotation(),
            light in [-1.0..1.0f64, -1.0..1.0f64, 0.2..1.0f64],
            slices in prop::sample::select(vec![6u32, 10, 16]),
        ) {
            let p = specular_only(sphere(slices, 64, rotate, light, 0.8));
            let gouraud = draw(&p, ShadingModel::Gouraud);
            let report = highlights(
                &gouraud, &draw(&p, ShadingModel::Phong), &reference(&p).unwrap(), &ObjectIds::of_prepared(&p),
            ).unwrap();
            let object = &p.objects[0];
            let viewer = Viewer::Direction(p.camera.eye() - p.camera.target());
            let normals = object.mesh.normals().unwrap();
            let brightest_vertex = |polygon: usize| {
                object.mesh.polygon(polygon).iter()
                    .map(|&v| shade(&p.lighting, &object.material, object.mesh.position(v), normals[v], &viewer).unwrap())
                    .map(shadelab::analysis::luminance)
                    .fold(0.0, f64::max)
            };
            // The polygons the analysis lists, by their reported peaks...
            for q in &report.polygons {
                let vertex = brightest_vertex(q.polygon as usize);
                prop_assert!(q.gouraud_peak <= vertex + 1e-9, "{} > {vertex}", q.gouraud_peak);
            }
            // ...and every pixel of every polygon.
            for (i, &id) in gouraud.polygons.as_slice().iter().enumerate() {
                if id != shadelab::raster::PolygonIdBuffer::NONE {
                    let value = shadelab::analysis::luminance(gouraud.colour[i]);
                    prop_assert!(value <= brightest_vertex(id as usize) + 1e-9);
                }
            }
        }
    }

    #[test]
    fn gouraud_s_highlight_is_too_big_at_low_tessellation_and_the_excess_shrinks() {
        let excess: Vec<i64> = [12u32, 16, 32, 64]
            .into_iter()
            .map(|slices| {
                let p = specular_only(sphere(slices, 128, [17.0, 29.0, 5.0], [0.3, 0.5, 1.0], 0.8));
                let report = highlights(
                    &draw(&p, ShadingModel::Gouraud),
                    &draw(&p, ShadingModel::Phong),
                    &reference(&p).unwrap(),
                    &ObjectIds::of_prepared(&p),
                )
                .unwrap();
                let o = report.objects[0];
                o.gouraud_area as i64 - o.reference_area as i64
            })
            .collect();
        assert!(excess[0] > 0, "{excess:?}");
        assert!(excess.windows(2).all(|w| w[1] < w[0]), "{excess:?}");
        assert!(excess[3].abs() * 5 < excess[0], "{excess:?}");
    }
}

mod t_junctions {
    use super::*;

    const T_SCENE: &str = r#"
[image]
width = 64
height = 64
[camera]
eye = [0.0, 0.0, 4.0]
target = [0.0, 0.0, 0.0]
projection = "orthographic"
height = 2.4
viewer = "infinite"
[lighting]
ambient = 0.0
[[lights]]
direction = [0.5, 0.3, 1.0]
[materials.m]
ka = 0.0
kd = 0.8
ks = 0.0
[[objects]]
primitive = "plane"
material = "m"
"#;

    /// The prepared T scene drawing `mesh` (world space, with normals) instead of its plane.
    fn with_mesh(base: &Prepared, mesh: Mesh) -> Prepared {
        let mut p = base.clone();
        p.objects[0].face_normals = mesh.face_normals();
        p.objects[0].mesh = mesh;
        p.objects[0].surface = None;
        p
    }

    /// The lecture's figure in the plane z = 0 with A–B vertical (x = 0, so that A, B and C
    /// stay collinear after the rasterizer's subpixel snapping): left triangle A B X, right
    /// triangles A Y C and C Y B.
    fn figure(ya: f64, yb: f64, t: f64, x: f64, y: f64, normals: [[f64; 2]; 5]) -> Mesh {
        let c = ya + t * (yb - ya);
        let positions = vec![
            DVec3::new(0.0, ya, 0.0),
            DVec3::new(0.0, yb, 0.0),
            DVec3::new(0.0, c, 0.0),
            DVec3::new(-x, (ya + yb) / 2.0, 0.0),
            DVec3::new(y, (ya + yb) / 2.0, 0.0),
        ];
        let normals = normals
            .iter()
            .map(|n| DVec3::new(n[0], n[1], 1.0).normalize())
            .collect();
        Mesh::new(positions, &[[0, 1, 3], [0, 4, 2], [2, 4, 1]], Some(normals)).unwrap()
    }

    fn colour(p: &Prepared, mesh: &Mesh, v: usize) -> [f64; 3] {
        let viewer = Viewer::Direction(p.camera.eye() - p.camera.target());
        shade(
            &p.lighting,
            &p.objects[0].material,
            mesh.position(v),
            mesh.normals().unwrap()[v],
            &viewer,
        )
        .unwrap()
        .channels()
    }

    proptest! {
        #![proptest_config(config(24))]

        #[test]
        fn the_seam_shows_when_c_differs_from_a_b_interpolation_and_both_fixes_remove_it(
            ya in -1.0..-0.6f64, yb in 0.6..1.0f64, t in 0.25..0.75f64,
            x in 0.5..1.1f64, y in 0.5..1.1f64,
            normals in prop::array::uniform5([-0.5..0.5f64, -0.5..0.5f64]),
        ) {
            let base = scene(T_SCENE);
            let mesh = figure(ya, yb, t, x, y, normals);
            let junctions = mesh.t_junctions(T_JUNCTION_TOLERANCE);
            prop_assert_eq!(junctions.len(), 1);
            let projector = Projector::new(&base.camera, Viewport::new(base.width, base.height).unwrap());
            let (a, b, c) = (mesh.position(0), mesh.position(1), mesh.position(2));
            let seam_of = |m: Mesh| {
                let p = with_mesh(&base, m);
                let fb = draw(&p, ShadingModel::Gouraud);
                (seam(&fb, &projector, a, b, &[c]), fb)
            };
            // C's own value against the left polygon's interpolation of A and B at C.
            let (ca, cb, cc) = (colour(&base, &mesh, 0), colour(&base, &mesh, 1), colour(&base, &mesh, 2));
            let difference = (0..3).map(|k| (cc[k] - (ca[k] + t * (cb[k] - ca[k]))).abs()).fold(0.0, f64::max);
            let (before, fb) = seam_of(mesh.clone());
            prop_assert!(before.samples > 10);
            // Snapping A, B and C to 1/256 pixel moves C's parameter along the ~50-pixel edge by
            // up to about 1e-4; allow 2e-3 of the A–B colour difference for it.
            let snapping = 2e-3 * (0..3).map(|k| (cb[k] - ca[k]).abs()).fold(0.0, f64::max);
            prop_assert!(before.max_jump <= difference + snapping + 1e-9, "{} > {difference}", before.max_jump);
            if difference > 1e-6 + 10.0 * snapping {
                // The seam peaks at C and falls linearly to the ends; the lines within
                // VERTEX_MARGIN of C (at least a quarter of the edge away from its ends) are skipped.
                prop_assert!(before.max_jump >= 0.6 * difference, "{} vs {difference}", before.max_jump);
            }
            let (ghost, ghost_fb) = seam_of(mesh.ghost_vertex_fixed(&junctions).unwrap());
            let (cut, _) = seam_of(mesh.subdivided(&junctions).unwrap());
            prop_assert!(ghost.max_jump <= SEAM_TOLERANCE && cut.max_jump <= SEAM_TOLERANCE, "{ghost:?} {cut:?}");
            prop_assert!(ghost.samples > 10 && cut.samples > 10);
            prop_assert_eq!(&ghost_fb.polygons, &fb.polygons, "the ghost vertex changes no pixel's polygon");
        }

        #[test]
        fn detection_finds_every_planted_junction_and_no_other(
            columns in 1usize..6,
            split in prop::collection::vec(any::<bool>(), 6),
            scale in 0.01..100.0f64,
        ) {
            let (mesh, planted) = planted_grid(columns, &split[..columns], scale);
            let mut found: Vec<(usize, usize)> =
                mesh.t_junctions(T_JUNCTION_TOLERANCE).iter().map(|j| (j.vertex, j.polygon)).collect();
            found.sort();
            prop_assert_eq!(&found, &planted);
            let junctions = mesh.t_junctions(T_JUNCTION_TOLERANCE);
            prop_assert!(mesh.ghost_vertex_fixed(&junctions).unwrap().t_junctions(T_JUNCTION_TOLERANCE).is_empty());
            prop_assert!(mesh.subdivided(&junctions).unwrap().t_junctions(T_JUNCTION_TOLERANCE).is_empty());
        }
    }

    /// Two rows of `columns` unit quads; bottom-row quad `i` is split in two when `split[i]`,
    /// which puts the new vertex of its top edge inside the edge of the quad above it.
    /// Returns the mesh and the planted (vertex, polygon) pairs.
    fn planted_grid(columns: usize, split: &[bool], scale: f64) -> (Mesh, Vec<(usize, usize)>) {
        let at = |x: f64, y: f64| DVec3::new(x * scale, y * scale, 0.0);
        let index = |i: usize, j: usize| j * (columns + 1) + i;
        let mut positions: Vec<DVec3> = (0..3)
            .flat_map(|j| (0..=columns).map(move |i| (i, j)))
            .map(|(i, j)| at(i as f64, j as f64))
            .collect();
        let mut polygons: Vec<Vec<usize>> = (0..columns)
            .map(|i| vec![index(i, 1), index(i + 1, 1), index(i + 1, 2), index(i, 2)])
            .collect();
        let mut planted = Vec::new();
        for (i, &halved) in split.iter().enumerate().take(columns) {
            let (a, b, c, d) = (index(i, 0), index(i + 1, 0), index(i + 1, 1), index(i, 1));
            if halved {
                let bottom = positions.len();
                positions.push(at(i as f64 + 0.5, 0.0));
                positions.push(at(i as f64 + 0.5, 1.0));
                let top = bottom + 1;
                polygons.push(vec![a, bottom, top, d]);
                polygons.push(vec![bottom, b, c, top]);
                planted.push((top, i));
            } else {
                polygons.push(vec![a, b, c, d]);
            }
        }
        planted.sort();
        (Mesh::new(positions, &polygons, None).unwrap(), planted)
    }

    #[test]
    fn the_real_meshes_and_the_primitives_have_no_t_junctions() {
        for name in ["teapot.obj", "suzanne.obj", "spot.obj", "fandisk.obj"] {
            let mesh = load_obj(meshes().join(name)).unwrap().mesh;
            let found: Vec<TJunction> = mesh.t_junctions(T_JUNCTION_TOLERANCE);
            assert!(found.is_empty(), "{name}: {:?}", &found[..found.len().min(3)]);
        }
        let sphere = shadelab::mesh::Primitive::uv_sphere(1.0, 16, 8).unwrap().mesh;
        assert!(sphere.t_junctions(T_JUNCTION_TOLERANCE).is_empty());
    }

    #[test]
    fn the_bundled_t_junction_mesh_is_the_example_and_has_one_junction() {
        let mesh = load_obj(meshes().join("t-junction.obj")).unwrap().mesh;
        let example = shadelab::mesh::t_junction_example();
        assert_eq!(mesh.polygon_count(), example.polygon_count());
        assert_eq!(mesh.t_junctions(T_JUNCTION_TOLERANCE).len(), 1);
    }
}

mod normals {
    use super::*;

    const CORRUGATED: &str = r#"
[image]
width = 96
height = 64
[camera]
eye = [0.0, 3.0, 6.0]
target = [0.0, 0.25, 0.0]
viewer = "infinite"
[lighting]
ambient = 0.0
[[lights]]
direction = [1.0, 0.8, 0.5]
[materials.m]
ka = 0.0
kd = 0.7
ks = 0.3
n = 16
[[objects]]
primitive = "corrugated"
ridges = 6
depth = 2.0
material = "m"
"#;

    fn largest_difference(a: &Framebuffer, b: &Framebuffer) -> f64 {
        a.colour
            .iter()
            .zip(&b.colour)
            .flat_map(|(p, q)| {
                p.channels()
                    .into_iter()
                    .zip(q.channels())
                    .map(|(x, y)| (x - y).abs())
            })
            .fold(0.0, f64::max)
    }

    #[test]
    fn corrugated_averaged_normals_are_unrepresentative_and_a_crease_threshold_fixes_gouraud() {
        let averaged = scene(CORRUGATED);
        let creased =
            scene(&CORRUGATED.replace("material = \"m\"\n", "material = \"m\"\ncrease_angle = 30\n"));
        let mesh = &averaged.objects[0].mesh;
        let bad = unrepresentative_normals(mesh, UNREPRESENTATIVE_DEGREES);
        // Every vertex but the two end columns' four sits between an up and a down slope.
        assert_eq!(bad.len(), mesh.vertex_count() - 4);
        assert!(unrepresentative_normals(&creased.objects[0].mesh, UNREPRESENTATIVE_DEGREES).is_empty());
        // A faceted surface under a directional light and a non-local viewer: flat shading is
        // exact. Gouraud with averaged normals is far from it, with creased normals equal.
        let exact = draw(&averaged, ShadingModel::Flat);
        let before = largest_difference(&draw(&averaged, ShadingModel::Gouraud), &exact);
        let after = largest_difference(&draw(&creased, ShadingModel::Gouraud), &exact);
        assert!(before > 0.1, "{before}");
        assert!(after < 1e-9, "{after}");
    }
}

mod snapshots {
    use super::*;
    use shadelab::analysis::normals::crease_fix;
    use shadelab::mesh::NormalWeighting;
    use std::fmt::Write;

    #[test]
    fn real_mesh_reports_are_stable() {
        let mut text = String::new();
        let light = shadelab::illum::Light::directional(DVec3::new(-0.4, 0.8, 0.6), Rgb::grey(1.0)).unwrap();
        let lighting = shadelab::illum::Lighting::new(Rgb::grey(1.0), vec![light]).unwrap();
        let viewer = Viewer::Direction(DVec3::new(0.0, 0.0, 1.0));
        for name in ["teapot.obj", "suzanne.obj", "spot.obj", "fandisk.obj"] {
            let mesh = load_obj(meshes().join(name)).unwrap().mesh;
            let (welded, _) = mesh.welded(1e-7 * mesh.bounding_box().unwrap().radius()).unwrap();
            let averaged = welded.with_vertex_normals(Default::default()).unwrap();
            let r = crease_fix(
                &averaged,
                NormalWeighting::Uniform,
                &lighting,
                &Material::plastic(),
                &viewer,
            )
            .unwrap();
            let worst = r.worst_degrees();
            writeln!(
                text,
                "{name:<12} {:>6} vertices  t-junctions {}  unrepresentative {:>4} (worst {worst:>5.1}°)  corner error {:.4}  creased: {:>6} vertices, {} unrepresentative, corner error {:.4}",
                r.vertices,
                averaged.t_junctions(T_JUNCTION_TOLERANCE).len(),
                r.unrepresentative.len(),
                r.shading_error,
                r.fixed_vertices,
                r.fixed_unrepresentative,
                r.fixed_shading_error,
            )
            .unwrap();
        }
        insta::assert_snapshot!(text);
    }

    #[test]
    fn mach_band_reports_on_real_meshes_are_stable() {
        let mut text = String::new();
        for name in ["suzanne.obj", "teapot.obj"] {
            let mut s = Scene::for_mesh(&meshes().join(name)).unwrap();
            (s.width, s.height) = (240, 180);
            let p = prepare(&s).unwrap();
            let adjacency = Adjacency::of_prepared(&p);
            for model in ShadingModel::ALL {
                let r = mach_bands(&draw(&p, model), &adjacency, &Dog::STANDARD);
                for (axis, s) in [("rows", r.rows), ("columns", r.columns)] {
                    writeln!(
                        text,
                        "{name:<12} {:<8} {axis:<8} measured {:>4}  C0 {:>4}  C1 {:>4}  smooth {:>4}  max|jump| {:.3e}  med|kink| {:.3e}  visible {:>4}",
                        model.name(), s.measured, s.c0, s.c1, s.smooth, s.max_jump, s.median_kink, s.visible_bands
                    )
                    .unwrap();
                }
            }
        }
        insta::assert_snapshot!(text);
    }
}

mod cli {
    use super::*;
    fn shadelab(args: &[&str]) -> (i32, String) {
        let r = crate::common::shadelab(args);
        (r.code, r.stdout)
    }

    #[test]
    fn analyze_t_junctions_reports_the_seam_and_both_fixes_bring_it_to_zero() {
        let scratch = crate::common::scratch();
        let dir = scratch.path();
        let fixed = dir.join("fixed.obj");
        let (code, out) = shadelab(&[
            "analyze",
            "exercises/scenes/t-junction.toml",
            "--t-junctions",
            "--fix",
            "ghost",
            "-o",
            fixed.to_str().unwrap(),
            "--out-dir",
            dir.to_str().unwrap(),
        ]);
        assert_eq!(code, 0, "{out}");
        assert!(out.contains("1 found"), "{out}");
        let fixed = load_obj(&fixed).unwrap().mesh;
        assert!(fixed.t_junctions(T_JUNCTION_TOLERANCE).is_empty());
        assert_eq!(
            fixed.polygon(0).len(),
            4,
            "the ghost corner is in the left triangle"
        );
    }

    #[test]
    fn analyze_highlights_reports_the_gouraud_miss_on_the_two_triangle_plane() {
        let scratch = crate::common::scratch();
        let out_dir = scratch.path().to_str().unwrap();
        let (code, out) = shadelab(&[
            "analyze",
            "exercises/scenes/highlight-plane.toml",
            "--highlights",
            "--out-dir",
            out_dir,
        ]);
        assert_eq!(code, 0, "{out}");
        assert!(out.contains("Gouraud misses: 1 (polygon 0)"), "{out}");
    }

    #[test]
    fn analyze_with_a_missing_scene_exits_2() {
        let (code, _) = shadelab(&["analyze", "no-such-scene.toml", "--mach-bands"]);
        assert_eq!(code, 2);
    }
}
