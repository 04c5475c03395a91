use super::*;
use glam::DMat4;

fn triangle() -> Mesh {
    Mesh::new(vec![DVec3::ZERO, DVec3::X, DVec3::Y], &[[0, 1, 2]], None).unwrap()
}

#[test]
fn constructor_rejects_out_of_range_indices_short_polygons_and_nan_positions() {
    let p = vec![DVec3::ZERO, DVec3::X, DVec3::Y];
    let err = Mesh::new(p.clone(), &[[0, 1, 3]], None).unwrap_err().to_string();
    assert!(err.contains("polygon 1") && err.contains("out of range"), "{err}");
    assert!(
        Mesh::new(p.clone(), &[vec![0, 1]], None)
            .unwrap_err()
            .to_string()
            .contains("at least 3")
    );
    let nan = vec![DVec3::ZERO, DVec3::new(f64::NAN, 0.0, 0.0), DVec3::Y];
    assert!(
        Mesh::new(nan, &[[0, 1, 2]], None)
            .unwrap_err()
            .to_string()
            .contains("vertex 2")
    );
    assert!(Mesh::new(p.clone(), &[[0, 1, 2]], Some(vec![DVec3::Z; 2])).is_err());
    assert!(Mesh::new(p, &[[0, 1, 2]], Some(vec![DVec3::ZERO; 3])).is_err());
}

#[test]
fn counts_centre_and_bounding_box_of_a_quad_and_a_triangle() {
    let p = vec![
        DVec3::ZERO,
        DVec3::X,
        DVec3::new(1.0, 1.0, 0.0),
        DVec3::Y,
        DVec3::new(0.0, 0.0, 2.0),
    ];
    let mesh = Mesh::new(p, &[vec![0, 1, 2, 3], vec![0, 3, 4]], None).unwrap();
    assert_eq!((mesh.polygon_count(), mesh.triangle_count()), (2, 3));
    assert_eq!(mesh.polygon_centre(0), DVec3::new(0.5, 0.5, 0.0));
    let bbox = mesh.bounding_box().unwrap();
    assert_eq!((bbox.min, bbox.max), (DVec3::ZERO, DVec3::new(1.0, 1.0, 2.0)));
    assert!((bbox.radius() - 6f64.sqrt() / 2.0).abs() < 1e-15);
    let fan = mesh.fan_triangulated();
    assert_eq!((fan.polygon_count(), fan.polygon(1)), (3, &[0, 2, 3][..]));
}

#[test]
fn transform_moves_normals_by_the_inverse_transpose() {
    // a plane x + y = const under a non-uniform scale (x2 in x): its normal becomes (1, 2, 0)/√5
    let n = DVec3::new(1.0, 1.0, 0.0).normalize();
    let mesh = triangle().with_normals(vec![n; 3]).unwrap();
    let moved = mesh
        .transformed(DMat4::from_scale(DVec3::new(2.0, 1.0, 1.0)))
        .unwrap();
    let expected = DVec3::new(1.0, 2.0, 0.0).normalize();
    assert!((moved.normals().unwrap()[0] - expected).length() < 1e-15);
    assert_eq!(moved.position(1), DVec3::new(2.0, 0.0, 0.0));
}

#[test]
fn mirroring_transform_keeps_face_normals_outward_by_reversing_corners() {
    let mirrored = triangle()
        .transformed(DMat4::from_scale(DVec3::new(1.0, 1.0, -1.0)))
        .unwrap();
    assert_eq!(mirrored.polygon(0), &[2, 1, 0]);
    assert_eq!(mirrored.face_normal(0), Some(-DVec3::Z));
}

#[test]
fn singular_or_projective_transforms_are_errors() {
    assert!(
        triangle()
            .transformed(DMat4::from_scale(DVec3::new(1.0, 0.0, 1.0)))
            .is_err()
    );
    assert!(
        triangle()
            .transformed(DMat4::perspective_rh_gl(1.0, 1.0, 0.1, 10.0))
            .is_err()
    );
}
