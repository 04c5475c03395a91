use super::*;
use crate::mesh::{NormalWeighting, polygon::face_normal};

/// Every face normal points away from `inside` (the centre of a closed convex primitive).
fn faces_point_outwards(mesh: &Mesh, inside: DVec3) -> bool {
    (0..mesh.polygon_count()).all(|p| {
        let n = mesh.face_normal(p).unwrap();
        n.dot(mesh.polygon_centre(p) - inside) > 0.0
    })
}

#[test]
fn uv_sphere_64_by_32_has_the_peer_renderers_counts_and_outward_faces() {
    let sphere = Primitive::uv_sphere(1.0, 64, 32).unwrap();
    let mesh = &sphere.mesh;
    assert_eq!(mesh.vertex_count(), 2 + 64 * 31);
    assert_eq!(
        (mesh.polygons_with_corners(3), mesh.polygons_with_corners(4)),
        (128, 64 * 30)
    );
    assert_eq!(mesh.triangle_count(), 3968);
    assert!(faces_point_outwards(mesh, DVec3::ZERO));
    assert_eq!(
        mesh.position(1),
        DVec3::new(
            0.0,
            (std::f64::consts::PI / 32.0).cos(),
            (std::f64::consts::PI / 32.0).sin()
        )
    );
}

#[test]
fn icosphere_level_2_has_320_outward_triangles_on_the_sphere() {
    let ico = Primitive::icosphere(2.0, 2).unwrap();
    assert_eq!((ico.mesh.polygon_count(), ico.mesh.vertex_count()), (320, 162));
    assert!(faces_point_outwards(&ico.mesh, DVec3::ZERO));
    assert!(
        ico.mesh
            .positions()
            .iter()
            .all(|p| (p.length() - 2.0).abs() < 1e-14)
    );
}

#[test]
fn capped_cylinder_has_outward_sides_and_caps_with_exact_normals() {
    let cylinder = Primitive::cylinder(1.0, 2.0, 12, 3, true).unwrap();
    let mesh = &cylinder.mesh;
    assert_eq!(mesh.polygon_count(), 12 * 3 + 2);
    assert!(faces_point_outwards(mesh, DVec3::ZERO));
    assert_eq!(mesh.face_normal(36), Some(DVec3::Y));
    let exact = cylinder.exact_vertex_normals().unwrap();
    assert_eq!(exact[mesh.vertex_count() - 1], -DVec3::Y);
    assert_eq!(
        cylinder.surface.exact_normal(DVec3::new(0.2, 1.0, 0.1)),
        Some(DVec3::Y)
    );
    assert_eq!(
        cylinder.surface.exact_normal(DVec3::new(1.0, 1.0, 0.0)),
        Some(DVec3::X)
    );
}

#[test]
fn floor_plane_quads_face_up() {
    let plane = Primitive::floor_plane(4.0, 3).unwrap();
    assert_eq!((plane.mesh.polygon_count(), plane.mesh.vertex_count()), (9, 16));
    assert!((0..9).all(|p| plane.mesh.face_normal(p) == Some(DVec3::Y)));
}

#[test]
fn corrugated_strip_averages_to_parallel_vertical_normals_with_every_weighting() {
    let strip = Primitive::corrugated(4, 1.0, 0.5, 2.0).unwrap();
    let mesh = &strip.mesh;
    for weighting in [
        NormalWeighting::Uniform,
        NormalWeighting::Area,
        NormalWeighting::Angle,
    ] {
        let normals = mesh.vertex_normals(weighting);
        // columns 1 … 2·ridges − 1 are shared by an up and a down slope
        for n in &normals[2..normals.len() - 2] {
            assert!((n.unwrap() - DVec3::Y).length() < 1e-12, "{weighting:?}: {n:?}");
        }
    }
    assert!((0..mesh.polygon_count()).all(|p| face_normal(&mesh.polygon_positions(p)).unwrap().y < 0.9));
}

#[test]
fn absurd_tessellation_parameters_are_errors_stating_the_limit() {
    let zero = Primitive::uv_sphere(1.0, 0, 8).unwrap_err().to_string();
    assert!(zero.contains("from 3 to 65536"), "{zero}");
    assert!(Primitive::uv_sphere(1.0, 8, 1_000_000_000).is_err());
    let many = Primitive::uv_sphere(1.0, 65_536, 65_536).unwrap_err().to_string();
    assert!(many.contains("4194304"), "{many}");
    assert!(
        Primitive::icosphere(1.0, 10)
            .unwrap_err()
            .to_string()
            .contains("0 to 9")
    );
    assert!(Primitive::floor_plane(f64::NAN, 3).is_err());
    assert!(Primitive::cylinder(1.0, -1.0, 8, 1, false).is_err());
    assert!(Primitive::corrugated(0, 1.0, 1.0, 1.0).is_err());
}
