//! Integration tests of the `mesh` and `projection` stages: real meshes, bad OBJ input,
//! properties of normals, welding, clipping and framing.

use glam::{DVec3, DVec4};
use proptest::prelude::*;
use shadelab::mesh::*;
use shadelab::projection::*;
use std::path::{Path, PathBuf};

use crate::common::config;

fn mesh_path(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/meshes")
        .join(name)
}

/// Angle in degrees between unit vectors, accurate near 0 (atan2 rather than acos).
fn degrees_between(a: DVec3, b: DVec3) -> f64 {
    a.cross(b).length().atan2(a.dot(b)).to_degrees()
}

mod real_meshes {
    use super::*;

    fn load(name: &str) -> LoadedObj {
        load_obj(mesh_path(name)).unwrap()
    }

    #[test]
    fn teapot_loads_with_3644_vertices_and_6320_triangles() {
        let teapot = load("teapot.obj");
        assert_eq!(teapot.mesh.vertex_count(), 3644);
        assert_eq!(teapot.mesh.polygons_with_corners(3), 6320);
        assert_eq!(teapot.mesh.polygon_count(), 6320);
        assert!(!teapot.report.file_normals);
    }

    #[test]
    fn suzanne_keeps_its_file_normals_and_468_quads_but_ear_clips_the_two_concave_ones() {
        let suzanne = load("suzanne.obj");
        let mesh = &suzanne.mesh;
        assert_eq!(mesh.vertex_count(), 507);
        // the file's 468 quads + 32 triangles: two quads (lines 1492-1493) have a slightly
        // reflex corner and are ear-clipped into two triangles each
        assert_eq!(suzanne.report.polygons_in_file, 500);
        assert_eq!(suzanne.report.triangulated_polygons, 2);
        let counts = (mesh.polygons_with_corners(4), mesh.polygons_with_corners(3));
        assert_eq!(counts, (466, 32 + 4), "{:?}", suzanne.report.warnings);
        assert!(
            suzanne.report.warnings[0]
                .ends_with("suzanne.obj:1492: concave 4-gon triangulated by ear clipping")
        );
        assert!(suzanne.report.file_normals);
        // the file's first normal, normalized
        let first = DVec3::new(0.744549, -0.641131, 0.186007).normalize();
        assert!(
            mesh.normals()
                .unwrap()
                .iter()
                .any(|&n| (n - first).length() < 1e-12)
        );
        // Suzanne's quads are not planar: the report says so instead of splitting them
        assert!(suzanne.report.non_planar_polygons > 400, "{:?}", suzanne.report);
    }

    #[test]
    fn spot_loads_2930_vertices_5856_triangles_despite_texture_seams() {
        let spot = load("spot.obj");
        assert_eq!(
            (spot.mesh.vertex_count(), spot.mesh.polygon_count()),
            (2930, 5856)
        );
    }

    #[test]
    fn fandisk_loads_6475_vertices_and_its_crease_angle_split_adds_vertices() {
        let fandisk = load("fandisk.obj").mesh;
        assert_eq!((fandisk.vertex_count(), fandisk.triangle_count()), (6475, 12946));
        let options = |crease| VertexNormalOptions {
            weighting: NormalWeighting::Area,
            crease_angle_degrees: Some(crease),
        };
        let smooth = fandisk
            .with_vertex_normals(VertexNormalOptions::default())
            .unwrap();
        let split = fandisk.with_vertex_normals(options(30.0)).unwrap();
        assert_eq!(smooth.vertex_count(), 6475);
        assert_eq!(split.vertex_count(), 7207, "measured at 30°");
        assert_eq!(split.polygon_count(), fandisk.polygon_count());
        assert!(split.vertex_count() > fandisk.with_vertex_normals(options(80.0)).unwrap().vertex_count());
    }

    #[test]
    fn welding_the_teapot_merges_its_403_seam_duplicates_and_is_idempotent() {
        let teapot = load("teapot.obj").mesh;
        let tolerance = 1e-6 * teapot.bounding_box().unwrap().diagonal().length();
        let (welded, report) = teapot.welded(tolerance).unwrap();
        assert_eq!(report.merged, 403);
        assert_eq!(welded.vertex_count(), 3644 - 403);
        assert_eq!(welded.polygon_count(), 6320);
        assert_eq!(welded.welded(tolerance).unwrap().1.merged, 0);
        // exact duplicates: a zero tolerance finds the same ones
        assert_eq!(teapot.welded(0.0).unwrap().1.merged, 403);
    }

    #[test]
    fn welded_teapot_vertex_normals_are_finite_unit_vectors_with_every_weighting() {
        let teapot = load("teapot.obj");
        let (welded, _) = teapot.mesh.welded(0.0).unwrap();
        for weighting in [
            NormalWeighting::Uniform,
            NormalWeighting::Area,
            NormalWeighting::Angle,
        ] {
            let options = VertexNormalOptions {
                weighting,
                crease_angle_degrees: Some(60.0),
            };
            let smooth = welded.with_vertex_normals(options).unwrap();
            assert!(
                smooth
                    .normals()
                    .unwrap()
                    .iter()
                    .all(|n| n.is_finite() && (n.length() - 1.0).abs() < 1e-12)
            );
        }
    }

    #[test]
    fn stanford_bunny_loads_its_69451_triangles_and_drops_its_unused_vertices() {
        let bunny = load("stanford-bunny.obj").mesh;
        // 35947 positions in the file, 1113 of them used by no face (dropped)
        assert_eq!((bunny.vertex_count(), bunny.polygon_count()), (34834, 69451));
    }

    #[test]
    fn writing_and_reading_back_an_obj_keeps_every_polygon_and_normal_bit_for_bit() {
        let suzanne = load("suzanne.obj").mesh;
        let scratch = crate::common::scratch();
        let path = scratch.path().join("suzanne-roundtrip.obj");
        write_obj(&suzanne, &path).unwrap();
        let again = load_obj(&path).unwrap().mesh;
        assert_eq!(again.polygon_count(), suzanne.polygon_count());
        for p in 0..suzanne.polygon_count() {
            assert_eq!(again.polygon_positions(p), suzanne.polygon_positions(p));
            let normals = |m: &Mesh| {
                m.polygon(p)
                    .iter()
                    .map(|&v| m.normals().unwrap()[v])
                    .collect::<Vec<_>>()
            };
            assert_eq!(normals(&again), normals(&suzanne));
        }
    }
}

mod bad_input {
    use super::*;

    /// Writes `text` as `name` in the scratch dir and returns the loading error's message.
    fn error_of(name: &str, text: &str) -> String {
        let scratch = crate::common::scratch();
        let path = crate::common::write(scratch.path(), name, text);
        let message = load_obj(&path).unwrap_err().to_string();
        assert!(message.contains(&path.display().to_string()), "{message}");
        message
    }

    const TRIANGLE: &str = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";

    #[test]
    fn a_missing_file_is_an_io_error_naming_it() {
        let scratch = crate::common::scratch();
        let path = scratch.path().join("does-not-exist.obj");
        let err = load_obj(&path).unwrap_err();
        assert!(matches!(err, shadelab::Error::Io { .. }));
        assert!(err.to_string().contains("does-not-exist.obj"), "{err}");
    }

    #[test]
    fn an_out_of_range_face_index_names_the_file_and_line() {
        let message = error_of("out-of-range.obj", &format!("{TRIANGLE}# a comment\nf 1 2 4\n"));
        assert!(
            message.contains("out-of-range.obj:5:") && message.contains("index 4"),
            "{message}"
        );
    }

    #[test]
    fn index_zero_and_too_negative_relative_indices_name_the_line() {
        assert!(error_of("zero.obj", &format!("{TRIANGLE}f 0 1 2\n")).contains("zero.obj:4:"));
        let message = error_of("relative.obj", &format!("{TRIANGLE}f -1 -2 -4\n"));
        assert!(
            message.contains("relative.obj:4:") && message.contains("-4"),
            "{message}"
        );
    }

    #[test]
    fn a_nan_coordinate_names_the_file_and_line() {
        let message = error_of("nan.obj", "v 0 0 0\nv 1 nan 0\nv 0 1 0\nf 1 2 3\n");
        assert!(
            message.contains("nan.obj:2:") && message.contains("non-finite"),
            "{message}"
        );
        assert!(error_of("inf.obj", "v 0 0 inf\nv 1 0 0\nv 0 1 0\nf 1 2 3\n").contains("inf.obj:1:"));
    }

    #[test]
    fn a_face_with_two_corners_names_the_file_and_line() {
        let message = error_of("short.obj", &format!("{TRIANGLE}\nf 1 2\n"));
        assert!(
            message.contains("short.obj:5:") && message.contains("at least 3"),
            "{message}"
        );
    }

    #[test]
    fn a_zero_normal_and_an_unreadable_number_name_the_line() {
        let message = error_of(
            "zero-normal.obj",
            &format!("{TRIANGLE}vn 0 0 0\nf 1//1 2//1 3//1\n"),
        );
        assert!(message.contains("zero-normal.obj:4:"), "{message}");
        assert!(error_of("garbage.obj", "v 0 zero 0\n").contains("garbage.obj:1:"));
        assert!(error_of("bad-index.obj", &format!("{TRIANGLE}f 1 2 x\n")).contains("bad-index.obj:4:"));
    }

    #[test]
    fn a_file_that_is_not_text_is_an_error_not_a_panic() {
        let scratch = crate::common::scratch();
        let path = scratch.path().join("binary.obj");
        std::fs::write(&path, [0xff, 0xfe, 0x00, 0x76]).unwrap();
        assert!(load_obj(&path).unwrap_err().to_string().contains("binary.obj"));
    }
}

mod normals {
    use super::*;

    fn weighting() -> impl Strategy<Value = NormalWeighting> {
        prop_oneof![
            Just(NormalWeighting::Uniform),
            Just(NormalWeighting::Area),
            Just(NormalWeighting::Angle)
        ]
    }

    proptest! {
        #![proptest_config(config(64))]

        /// On an ellipsoid (a scaled UV sphere, convex) every averaged vertex normal is a unit
        /// vector, and it is within 90° of each adjacent face normal wherever those face normals
        /// are pairwise within 90° (then `N_i · Σ w_j N_j ≥ w_i > 0`). Without that condition the
        /// claim is false even on convex meshes: see the tall three-sided spike below.
        #[test]
        fn vertex_normals_of_convex_meshes_are_unit_and_within_90_degrees_of_adjacent_faces(
            slices in 3usize..24, stacks in 2usize..16, weighting in weighting(),
            scale in (0.2f64..5.0, 0.2f64..5.0, 0.2f64..5.0),
        ) {
            let matrix = glam::DMat4::from_scale(DVec3::new(scale.0, scale.1, scale.2));
            let mesh = Primitive::uv_sphere(1.0, slices, stacks).unwrap().mesh.transformed(matrix).unwrap();
            let normals = mesh.vertex_normals(weighting);
            let faces = faces_around_vertices(&mesh);
            for (v, around) in faces.iter().enumerate() {
                let n = normals[v].unwrap();
                prop_assert!((n.length() - 1.0).abs() < 1e-12);
                let pairwise_within_90 = around.iter().all(|a| around.iter().all(|b| a.dot(*b) >= 0.0));
                if pairwise_within_90 {
                    prop_assert!(around.iter().all(|f| n.dot(*f) > 0.0), "vertex {}", v);
                }
            }
        }

        /// Splitting a planar quad along a diagonal changes no angle-weighted vertex normal
        /// (the two corner angles at the diagonal's ends add up to the quad's), and no
        /// area-weighted normal at the diagonal's ends (Newell vectors add up); area weighting
        /// does change at the other two corners, which see only one half's area.
        #[test]
        fn splitting_a_planar_quad_keeps_angle_weighted_normals_and_area_weighted_ones_on_the_diagonal(
            heights in proptest::collection::vec(-0.5f64..0.5, 9), slope in (-0.5f64..0.5, -0.5f64..0.5),
            diagonal in any::<bool>(),
        ) {
            // a 2 × 2 grid of quads around the centre vertex 4; quad [0, 3, 4, 1] is planar
            let mut positions: Vec<DVec3> = (0..9)
                .map(|i| DVec3::new((i % 3) as f64, heights[i], (i / 3) as f64))
                .collect();
            for v in [0, 1, 3, 4] {
                positions[v].y = slope.0 * positions[v].x + slope.1 * positions[v].z;
            }
            let quads = [[0, 3, 4, 1], [1, 4, 5, 2], [3, 6, 7, 4], [4, 7, 8, 5]];
            let whole = Mesh::new(positions.clone(), &quads, None).unwrap();
            let [a, b, c, d] = quads[0];
            let (halves, ends) = if diagonal {
                ([vec![a, b, c], vec![a, c, d]], [a, c])
            } else {
                ([vec![a, b, d], vec![b, c, d]], [b, d])
            };
            let mut polygons: Vec<Vec<usize>> = quads[1..].iter().map(|q| q.to_vec()).collect();
            polygons.extend(halves);
            let split = Mesh::new(positions, &polygons, None).unwrap();
            let compare = |weighting, vertices: &[usize]| {
                let (n1, n2) = (whole.vertex_normals(weighting), split.vertex_normals(weighting));
                vertices.iter().all(|&v| (n1[v].unwrap() - n2[v].unwrap()).length() < 1e-12)
            };
            prop_assert!(compare(NormalWeighting::Angle, &(0..9).collect::<Vec<_>>()));
            prop_assert!(compare(NormalWeighting::Area, &ends));
        }

        /// Welding changes no polygon count, leaves vertices pairwise apart, and a second weld
        /// merges nothing.
        #[test]
        fn welding_is_idempotent_and_keeps_the_polygon_count(
            points in proptest::collection::vec((0i32..6, 0i32..6, 0i32..6), 3..30),
            triangles in proptest::collection::vec((0usize..1000, 0usize..1000, 0usize..1000), 1..30),
            jitter in 0.0f64..0.3,
        ) {
            // grid points (spacing 1) duplicated with a jitter below the tolerance 0.4
            let mut positions = Vec::new();
            for &(x, y, z) in &points {
                let p = DVec3::new(x as f64, y as f64, z as f64);
                positions.extend([p, p + DVec3::splat(jitter / 2.0)]);
            }
            let n = positions.len();
            let polygons: Vec<[usize; 3]> = triangles.iter().map(|&(a, b, c)| [a % n, b % n, c % n]).collect();
            let mesh = Mesh::new(positions, &polygons, None).unwrap();
            let (once, report) = mesh.welded(0.4).unwrap();
            prop_assert_eq!(once.polygon_count(), mesh.polygon_count());
            prop_assert!(report.merged >= n / 2);
            let (twice, again) = once.welded(0.4).unwrap();
            prop_assert_eq!(again.merged, 0);
            prop_assert_eq!(twice, once);
        }
    }

    /// The unit normals of the faces around each vertex.
    fn faces_around_vertices(mesh: &Mesh) -> Vec<Vec<DVec3>> {
        let mut around = vec![Vec::new(); mesh.vertex_count()];
        for p in 0..mesh.polygon_count() {
            for &v in mesh.polygon(p) {
                around[v].push(mesh.face_normal(p).unwrap());
            }
        }
        around
    }

    /// Regression (found by the property above): at the tip of a tall, flattened three-sided
    /// spike (a 3 × 2 UV sphere scaled by (0.2, 4.33, 1.05)) two side faces face ±x and the back
    /// face −z; the lecture's average points mostly −z, more than 90° from both side faces.
    #[test]
    fn the_averaged_normal_of_a_sharp_convex_spike_can_face_away_from_its_own_faces() {
        let matrix = glam::DMat4::from_scale(DVec3::new(0.2, 4.333, 1.047));
        let mesh = Primitive::uv_sphere(1.0, 3, 2)
            .unwrap()
            .mesh
            .transformed(matrix)
            .unwrap();
        let tip = mesh.vertex_normals(NormalWeighting::Uniform)[0].unwrap();
        let behind = faces_around_vertices(&mesh)[0]
            .iter()
            .filter(|f| tip.dot(**f) < 0.0)
            .count();
        assert_eq!(behind, 2, "tip normal {tip}");
    }

    /// The largest angle (degrees) between the UV sphere's averaged vertex normals and the
    /// exact ones, `2n` slices × `n` stacks.
    fn sphere_normal_error(n: usize, weighting: NormalWeighting) -> f64 {
        let sphere = Primitive::uv_sphere(1.0, 2 * n, n).unwrap();
        let exact = sphere.exact_vertex_normals().unwrap();
        let averaged = sphere.mesh.vertex_normals(weighting);
        averaged
            .iter()
            .zip(exact)
            .map(|(a, &e)| degrees_between(a.unwrap(), e))
            .fold(0.0, f64::max)
    }

    /// Measured (max angle to the exact normal, 2n × n sphere): uniform 0.042° at n = 8,
    /// 0.0027° at 16, 1.7e-4° at 32, 1.0e-5° at 64, O(h⁴) (the ring symmetry cancels the
    /// lower orders); angle weighting 1.27°, 0.34°, 0.087°, O(h²); area weighting 5.5°, 2.8°,
    /// 1.4°, only O(h): the quads towards the equator are larger and pull the normal there.
    #[test]
    fn uv_sphere_averaged_normals_converge_to_the_exact_normals_at_the_measured_rates() {
        let uniform: Vec<f64> = [8, 16, 32]
            .iter()
            .map(|&n| sphere_normal_error(n, NormalWeighting::Uniform))
            .collect();
        assert!(
            uniform[0] < 0.05 && uniform[1] < 0.003 && uniform[2] < 2e-4,
            "{uniform:?}"
        );
        assert!(
            uniform[0] / uniform[1] > 12.0 && uniform[1] / uniform[2] > 12.0,
            "{uniform:?}"
        );
        let angle: Vec<f64> = [8, 16, 32]
            .iter()
            .map(|&n| sphere_normal_error(n, NormalWeighting::Angle))
            .collect();
        assert!(angle[2] < 0.09 && angle[1] / angle[2] > 3.5, "{angle:?}");
        let area: Vec<f64> = [8, 16, 32]
            .iter()
            .map(|&n| sphere_normal_error(n, NormalWeighting::Area))
            .collect();
        assert!(area[2] < 1.5 && area[1] / area[2] > 1.8, "{area:?}");
    }

    #[test]
    fn icosphere_averaged_normals_approach_the_exact_ones_as_it_is_subdivided() {
        let error = |level| {
            let ico = Primitive::icosphere(1.0, level).unwrap();
            let averaged = ico.mesh.vertex_normals(NormalWeighting::Uniform);
            let exact = ico.exact_vertex_normals().unwrap();
            averaged
                .iter()
                .zip(exact)
                .map(|(a, &e)| degrees_between(a.unwrap(), e))
                .fold(0.0, f64::max)
        };
        // levels 0 and 1 are exact by symmetry; from level 2 on the error roughly halves
        let errors: Vec<f64> = (0..=5).map(error).collect();
        assert!(errors[0] < 1e-12 && errors[1] < 1e-12, "{errors:?}");
        assert!(errors[2..].windows(2).all(|w| w[1] < 0.7 * w[0]), "{errors:?}");
        assert!(errors[5] < 0.15, "{errors:?}");
    }

    #[test]
    fn cylinder_side_vertex_normals_are_radial_when_caps_have_their_own_vertices() {
        let cylinder = Primitive::cylinder(1.0, 2.0, 16, 2, true).unwrap();
        let smooth = cylinder.mesh.vertex_normals(NormalWeighting::Uniform);
        let exact = cylinder.exact_vertex_normals().unwrap();
        for (n, &e) in smooth.iter().zip(exact) {
            assert!((n.unwrap() - e).length() < 1e-12);
        }
        assert!(cylinder.mesh_with_exact_normals().unwrap().normals().is_some());
    }
}

mod clipping {
    use super::*;

    /// Attributes that are a fixed linear function of the clip position: interpolation that is
    /// linear in clip space must reproduce them exactly at new vertices.
    fn linear_attributes(p: DVec4) -> [f64; 2] {
        [p.x + 2.0 * p.z - p.w, 3.0 * p.y - 0.5 * p.z + 1.0]
    }

    fn polygon(points: &[(f64, f64, f64, f64)]) -> ClipPolygon {
        let mut polygon = ClipPolygon::new(2);
        for &(x, y, z, w) in points {
            let p = DVec4::new(x, y, z, w);
            polygon.push(p, &linear_attributes(p));
        }
        polygon
    }

    fn clip_point() -> impl Strategy<Value = (f64, f64, f64, f64)> {
        (-5.0f64..5.0, -5.0f64..5.0, -5.0f64..5.0, 0.1f64..5.0)
    }

    proptest! {
        #![proptest_config(config(256))]

        #[test]
        fn clipped_polygons_lie_in_the_half_space_with_linearly_interpolated_attributes(
            points in proptest::collection::vec(clip_point(), 3..9),
            far in any::<bool>(),
        ) {
            let plane = if far { ClipPlane::Far } else { ClipPlane::Near };
            let clipped = polygon(&points).clipped(plane);
            for v in 0..clipped.len() {
                let p = clipped.position(v);
                prop_assert!(plane.distance(p) >= -1e-12 * p.abs().max_element());
                let expected = linear_attributes(p);
                for (a, e) in clipped.attributes(v).iter().zip(expected) {
                    prop_assert!((a - e).abs() < 1e-9 * (1.0 + e.abs()), "{} vs {}", a, e);
                }
            }
            prop_assert!(clipped.is_empty() || clipped.len() >= 3);
        }

        #[test]
        fn a_polygon_wholly_inside_is_unchanged_and_one_wholly_outside_is_empty(
            points in proptest::collection::vec((-5.0f64..5.0, -5.0f64..5.0, 0.0f64..0.99, 0.1f64..5.0), 3..9),
        ) {
            // z = f·w with f in [0, 1): inside both planes; z = −(1 + f)·w − 0.01: outside near
            let inside: Vec<_> = points.iter().map(|&(x, y, f, w)| (x, y, f * w, w)).collect();
            let outside: Vec<_> = points.iter().map(|&(x, y, f, w)| (x, y, -(1.0 + f) * w - 0.01, w)).collect();
            prop_assert_eq!(polygon(&inside).clipped(ClipPlane::Near), polygon(&inside));
            prop_assert!(polygon(&outside).clipped(ClipPlane::Near).is_empty());
        }
    }

    #[test]
    fn a_polygon_crossing_the_near_plane_is_clipped_not_dropped_and_stays_finite_on_screen() {
        let projection = Projection::Perspective {
            fov_y_degrees: 60.0,
            near: 1.0,
            far: 100.0,
        };
        let camera = Camera::new(DVec3::ZERO, -DVec3::Z, DVec3::Y, projection).unwrap();
        let projector = Projector::new(&camera, Viewport::new(64, 64).unwrap());
        // a floor quad running from behind the eye to far in front of it
        let quad = [
            DVec3::new(-1.0, -1.0, 5.0),
            DVec3::new(1.0, -1.0, 5.0),
            DVec3::new(1.0, -1.0, -20.0),
            DVec3::new(-1.0, -1.0, -20.0),
        ];
        let world_z: Vec<f64> = quad.iter().map(|p| p.z).collect();
        let screen = projector.polygon(&quad, &world_z, 1);
        assert_eq!(screen.len(), 4);
        for (v, s) in screen.vertices().iter().enumerate() {
            assert!(
                s.x.is_finite() && s.y.is_finite() && (-1e-12..=1.0).contains(&s.depth),
                "{s:?}"
            );
            // the carried world z is −1 (the near plane) at the two new vertices
            assert!(screen.attributes(v)[0] <= -1.0 + 1e-12);
        }
    }
}

mod framing {
    use super::*;

    proptest! {
        #![proptest_config(config(128))]

        #[test]
        fn framing_puts_the_whole_bounding_box_inside_the_viewport(
            min in (-100.0f64..100.0, -100.0f64..100.0, -100.0f64..100.0),
            size in (0.01f64..50.0, 0.01f64..50.0, 0.01f64..50.0),
            width in 1u32..2000, height in 1u32..2000,
        ) {
            let min = DVec3::new(min.0, min.1, min.2);
            let bbox = BoundingBox { min, max: min + DVec3::new(size.0, size.1, size.2) };
            let camera = Camera::framing(&bbox, width, height).unwrap();
            let projector = Projector::new(&camera, Viewport::new(width, height).unwrap());
            let tolerance = 1e-9 * f64::from(width.max(height));
            for corner in bbox.corners() {
                let s = projector.project_point(corner).unwrap();
                prop_assert!(s.x >= -tolerance && s.x <= f64::from(width) + tolerance, "{:?}", s);
                prop_assert!(s.y >= -tolerance && s.y <= f64::from(height) + tolerance, "{:?}", s);
                prop_assert!(s.depth > 0.0 && s.depth < 1.0, "{:?}", s);
            }
        }
    }

    #[test]
    fn framing_follows_the_peer_renderers_rule() {
        let bbox = BoundingBox {
            min: DVec3::new(-1.0, -2.0, -3.0),
            max: DVec3::new(3.0, 2.0, 1.0),
        };
        let camera = Camera::framing(&bbox, 1024, 1024).unwrap();
        let r = bbox.radius();
        let d = r / 22.5f64.to_radians().sin();
        assert!((camera.eye().distance(camera.target()) - d).abs() < 1e-12);
        assert_eq!(camera.target(), bbox.centre());
        let direction = (camera.eye() - camera.target()).normalize();
        assert!((direction - DVec3::new(0.4, 0.35, 1.0).normalize()).length() < 1e-12);
        let Projection::Perspective {
            fov_y_degrees,
            near,
            far,
        } = camera.projection()
        else {
            panic!("framing gives a perspective camera");
        };
        assert_eq!(fov_y_degrees, 45.0);
        assert!((near - (d - 1.5 * r).max(0.01 * d)).abs() < 1e-12 && (far - (d + 1.5 * r)).abs() < 1e-12);
    }

    #[test]
    fn cameras_and_viewports_with_bad_parameters_are_errors() {
        let perspective = |fov_y_degrees, near, far| Projection::Perspective {
            fov_y_degrees,
            near,
            far,
        };
        let camera = |eye: DVec3, up: DVec3, projection| Camera::new(eye, DVec3::ZERO, up, projection);
        let good = perspective(45.0, 0.1, 10.0);
        assert!(camera(DVec3::Z, DVec3::Y, good).is_ok());
        assert!(camera(DVec3::ZERO, DVec3::Y, good).is_err(), "eye = target");
        assert!(
            camera(DVec3::Y, DVec3::Y, good).is_err(),
            "up parallel to the view"
        );
        assert!(camera(DVec3::Z, DVec3::ZERO, good).is_err(), "zero up");
        for bad in [
            perspective(0.0, 0.1, 10.0),
            perspective(180.0, 0.1, 10.0),
            perspective(45.0, 0.0, 10.0),
        ] {
            assert!(camera(DVec3::Z, DVec3::Y, bad).is_err(), "{bad:?}");
        }
        assert!(
            camera(DVec3::Z, DVec3::Y, perspective(45.0, 1.0, 1.0)).is_err(),
            "near = far"
        );
        let ortho = Projection::Orthographic {
            height: 2.0,
            near: -1.0,
            far: 1.0,
        };
        assert!(camera(DVec3::Z, DVec3::Y, ortho).is_ok());
        assert!(
            camera(
                DVec3::Z,
                DVec3::Y,
                Projection::Orthographic {
                    height: 0.0,
                    near: 0.0,
                    far: 1.0
                }
            )
            .is_err()
        );
        assert!(Viewport::new(0, 10).is_err() && Viewport::new(10, 100_000).is_err());
        let point = BoundingBox {
            min: DVec3::ONE,
            max: DVec3::ONE,
        };
        assert!(Camera::framing(&point, 64, 64).is_err());
    }

    #[test]
    fn orthographic_camera_maps_its_height_to_the_viewport_and_has_inverse_w_one() {
        let projection = Projection::Orthographic {
            height: 4.0,
            near: 0.5,
            far: 10.0,
        };
        let camera = Camera::new(DVec3::new(0.0, 0.0, 5.0), DVec3::ZERO, DVec3::Y, projection).unwrap();
        let projector = Projector::new(&camera, Viewport::new(100, 50).unwrap());
        let top_right = projector.project_point(DVec3::new(4.0, 2.0, 0.0)).unwrap();
        assert!((top_right.x - 100.0).abs() < 1e-12 && top_right.y.abs() < 1e-12);
        assert_eq!(top_right.inverse_w, 1.0);
    }
}
