//! [`Scene`] → the scene TOML format (`docs/scenes.md`), the way back of [`super::parse`]:
//! `Scene::parse(to_toml(s))` gives `s` again (the name aside), so a scene set up in
//! `shadelab serve` can be saved and rendered with `shadelab render`.
//!
//! In: a validated scene and a header comment. Out: TOML text, sections in the order of the
//! format's documentation. Numbers are written in Rust's shortest round-trip form, so they
//! read back to the same bits; a directional light's direction is its stored, normalized one
//! (normalized again on reading, which may move its last bit). An object's transform is
//! written as `translate`, `rotate`, `scale` when those give back the same matrix bit for bit,
//! else as the `matrix` it is. Mesh paths are written as the scene holds them (resolved
//! against the folder of the file the scene was read from); materials keep their names, with
//! `-2`, `-3`, … appended when two objects share a name but not a material.

use super::*;
use crate::illum::{Attenuation, Light, LightSource, SpecularModel};
use std::fmt::Write;

fn number(v: f64) -> String {
    format!("{v:?}")
}

fn triple(c: [f64; 3]) -> String {
    format!("[{}, {}, {}]", number(c[0]), number(c[1]), number(c[2]))
}

fn colour(c: Rgb<f64>) -> String {
    if c.is_grey() {
        number(c.r)
    } else {
        triple(c.channels())
    }
}

fn string(s: &str) -> String {
    toml::Value::String(s.to_string()).to_string()
}

/// The scene as TOML, after `header` (each line written as a `#` comment).
pub fn to_toml(scene: &Scene, header: &str) -> String {
    let mut out = String::new();
    for line in header.lines() {
        let _ = writeln!(out, "# {line}");
    }
    image(&mut out, scene);
    camera(&mut out, scene);
    lighting(&mut out, &scene.lighting);
    conventions(&mut out, &scene.conventions);
    let names = material_names(&scene.objects);
    let mut written: Vec<&str> = Vec::new();
    for (name, object) in names.iter().zip(&scene.objects) {
        if !written.contains(&name.as_str()) {
            written.push(name);
            material(&mut out, name, &object.material);
        }
    }
    for (object, name) in scene.objects.iter().zip(&names) {
        self::object(&mut out, object, name);
    }
    out
}

fn image(out: &mut String, scene: &Scene) {
    let _ = writeln!(out, "\n[image]");
    let _ = writeln!(out, "width = {}\nheight = {}", scene.width, scene.height);
    let _ = writeln!(out, "background = {}", triple(scene.background.channels()));
}

fn camera(out: &mut String, scene: &Scene) {
    let c = &scene.camera;
    let _ = writeln!(out, "\n[camera]");
    if let Some((eye, target, up)) = c.look_at {
        let _ = writeln!(out, "eye = {}", triple(eye.to_array()));
        let _ = writeln!(out, "target = {}", triple(target.to_array()));
        let _ = writeln!(out, "up = {}", triple(up.to_array()));
    }
    match c.projection {
        ProjectionKind::Perspective { fov_y_degrees } => {
            let _ = writeln!(
                out,
                "projection = \"perspective\"\nfov_y = {}",
                number(fov_y_degrees)
            );
        }
        ProjectionKind::Orthographic { height } => {
            let _ = writeln!(out, "projection = \"orthographic\"\nheight = {}", number(height));
        }
    }
    if let Some((near, far)) = c.near_far {
        let _ = writeln!(out, "near = {}\nfar = {}", number(near), number(far));
    }
    let viewer = match scene.viewer {
        ViewerKind::Local => "local",
        ViewerKind::Infinite => "infinite",
    };
    let _ = writeln!(out, "viewer = \"{viewer}\"");
}

fn lighting(out: &mut String, lighting: &Lighting<f64>) {
    let _ = writeln!(out, "\n[lighting]");
    let _ = writeln!(out, "ambient = {}", colour(lighting.ambient));
    let model = match lighting.specular_model {
        SpecularModel::Phong => "phong",
        SpecularModel::Blinn => "blinn",
    };
    let _ = writeln!(out, "specular_model = \"{model}\"");
    if let Some(t) = lighting.transmitted {
        let _ = writeln!(out, "transmitted = {}", colour(t));
    }
    for light in &lighting.lights {
        self::light(out, light);
    }
}

/// `[conventions]`: the keys that differ from the lecture's, except `specular`, which
/// `lighting.specular_model` already says (the reader refuses both).
fn conventions(out: &mut String, conventions: &Conventions) {
    let mut base = Conventions::lecture();
    base.specular = conventions.specular;
    let differences = conventions.differences(&base);
    if differences.is_empty() {
        return;
    }
    let _ = writeln!(out, "\n[conventions]");
    for difference in differences {
        let (key, value) = difference.split_once('=').expect("key=value");
        let value = match value {
            "true" | "false" => value.to_string(),
            _ => string(value),
        };
        let _ = writeln!(out, "{key} = {value}");
    }
}

fn light(out: &mut String, light: &Light<f64>) {
    let _ = writeln!(out, "\n[[lights]]");
    match *light.source() {
        LightSource::Directional { towards } => {
            let _ = writeln!(
                out,
                "type = \"directional\"\ndirection = {}",
                triple(towards.to_array())
            );
        }
        LightSource::Point { position } => {
            let _ = writeln!(
                out,
                "type = \"point\"\nposition = {}",
                triple(position.to_array())
            );
        }
    }
    let _ = writeln!(out, "intensity = {}", colour(light.intensity()));
    match *light.attenuation() {
        Attenuation::None => {}
        Attenuation::Lecture { k, from } => {
            let from = from.name();
            let _ = writeln!(
                out,
                "attenuation = {{ kind = \"lecture\", k = {}, from = \"{from}\" }}",
                number(k)
            );
        }
        Attenuation::Polynomial {
            constant,
            linear,
            quadratic,
        } => {
            let _ = writeln!(
                out,
                "attenuation = {{ kind = \"polynomial\", constant = {}, linear = {}, quadratic = {} }}",
                number(constant),
                number(linear),
                number(quadratic)
            );
        }
    }
}

fn material(out: &mut String, name: &str, material: &Material<f64>) {
    let _ = writeln!(out, "\n[materials.{}]", key(name));
    let _ = writeln!(out, "ka = {}", colour(material.ambient()));
    let _ = writeln!(out, "kd = {}", colour(material.diffuse()));
    let _ = writeln!(out, "ks = {}", colour(material.specular()));
    let _ = writeln!(out, "n = {}", number(material.shininess()));
    if material.transmission() != Rgb::zero() {
        let _ = writeln!(out, "kt = {}", colour(material.transmission()));
    }
}

/// A table key: bare when it can be, quoted otherwise.
fn key(name: &str) -> String {
    let bare = !name.is_empty()
        && name
            .chars()
            .all(|c| c.is_ascii_alphanumeric() || c == '_' || c == '-');
    if bare { name.to_string() } else { string(name) }
}

/// Each object's material name, made unique where objects share a name but not a material:
/// the first keeps the name, the others get `-2`, `-3`, ….
fn material_names(objects: &[Object]) -> Vec<String> {
    // (the name written, the object's own name, the material)
    let mut given: Vec<(String, &str, Material<f64>)> = Vec::new();
    objects
        .iter()
        .map(|o| {
            let same =
                |(_, base, m): &&(String, &str, Material<f64>)| *base == o.material_name && *m == o.material;
            if let Some((name, _, _)) = given.iter().find(same) {
                return name.clone();
            }
            let mut name = o.material_name.clone();
            let mut k = 2;
            while given.iter().any(|(n, _, _)| *n == name) {
                name = format!("{}-{k}", o.material_name);
                k += 1;
            }
            given.push((name.clone(), &o.material_name, o.material));
            name
        })
        .collect()
}

fn object(out: &mut String, o: &Object, material: &str) {
    let _ = writeln!(out, "\n[[objects]]");
    match &o.shape {
        Shape::UvSphere { stacks, slices } => {
            let _ = writeln!(
                out,
                "primitive = \"uv_sphere\"\nstacks = {stacks}\nslices = {slices}"
            );
        }
        Shape::Icosphere { level } => {
            let _ = writeln!(out, "primitive = \"icosphere\"\nlevel = {level}");
        }
        Shape::Plane { divisions, size } => {
            let _ = writeln!(
                out,
                "primitive = \"plane\"\ndivisions = {divisions}\nsize = {}",
                number(*size)
            );
        }
        Shape::Cylinder { slices, stacks, caps } => {
            let _ = writeln!(
                out,
                "primitive = \"cylinder\"\nslices = {slices}\nstacks = {stacks}\ncaps = {caps}"
            );
        }
        Shape::Corrugated { ridges, depth } => {
            let _ = writeln!(
                out,
                "primitive = \"corrugated\"\nridges = {ridges}\ndepth = {}",
                number(*depth)
            );
        }
        Shape::Obj(path) => {
            let _ = writeln!(
                out,
                "mesh = {}",
                string(&path.to_string_lossy().replace('\\', "/"))
            );
        }
    }
    let _ = writeln!(out, "material = {}", string(material));
    transform(out, o.transform);
    let normals = match o.normals.source {
        VertexNormals::Averaged(NormalWeighting::Uniform) => "uniform",
        VertexNormals::Averaged(NormalWeighting::Area) => "area",
        VertexNormals::Averaged(NormalWeighting::Angle) => "angle",
        VertexNormals::Exact => "exact",
    };
    let _ = writeln!(out, "normals = \"{normals}\"");
    if let Some(a) = o.normals.crease_angle {
        let _ = writeln!(out, "crease_angle = {}", number(a));
    }
    let _ = writeln!(out, "weld = {}", o.normals.weld);
    let _ = writeln!(out, "file_normals = {}", o.normals.keep_file_normals);
}

fn transform(out: &mut String, m: DMat4) {
    if m == DMat4::IDENTITY {
        return;
    }
    let (scale, rotation, translate) = m.to_scale_rotation_translation();
    let (z, y, x) = rotation.to_euler(glam::EulerRot::ZYX);
    let degrees = DVec3::new(x.to_degrees(), y.to_degrees(), z.to_degrees());
    let rotate = if rotation == glam::DQuat::IDENTITY {
        DVec3::ZERO
    } else {
        degrees
    };
    if super::parse::compose(translate, rotate, scale) == m {
        if translate != DVec3::ZERO {
            let _ = writeln!(out, "translate = {}", triple(translate.to_array()));
        }
        if rotate != DVec3::ZERO {
            let _ = writeln!(out, "rotate = {}", triple(rotate.to_array()));
        }
        if scale != DVec3::ONE {
            let _ = writeln!(out, "scale = {}", triple(scale.to_array()));
        }
    } else {
        let rows: Vec<String> = (0..4)
            .map(|r| format!("[{}]", row(m.row(r).to_array())))
            .collect();
        let _ = writeln!(out, "matrix = [{}]", rows.join(", "));
    }
}

fn row(values: [f64; 4]) -> String {
    values.iter().map(|&v| number(v)).collect::<Vec<_>>().join(", ")
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::illum::DistanceFrom;

    /// The scene read back from its TOML, named as the original; its directional lights
    /// checked to be the original's within an ulp or two (normalized once more on reading)
    /// and then set to the original's, so the rest can be compared exactly.
    fn round_trip(scene: &Scene) -> Scene {
        let text = to_toml(scene, "a test");
        let mut again = Scene::parse(&scene.name, &text).unwrap_or_else(|e| panic!("{e}\n{text}"));
        again.name = scene.name.clone();
        assert_eq!(again.lighting.lights.len(), scene.lighting.lights.len());
        for (read, written) in again.lighting.lights.iter_mut().zip(&scene.lighting.lights) {
            if let (LightSource::Directional { towards: a }, LightSource::Directional { towards: b }) =
                (read.source(), written.source())
            {
                assert!(
                    (*a - *b).abs().max_element() <= 4.0 * f64::EPSILON,
                    "{a} against {b}"
                );
                *read = *written;
            }
        }
        again
    }

    #[test]
    fn the_default_scene_reads_back_from_its_toml() {
        let scene = Scene::default_scene();
        assert_eq!(round_trip(&scene), scene);
    }

    #[test]
    fn a_mesh_scene_and_the_peer_sphere_read_back_from_their_toml() {
        for scene in [
            Scene::for_mesh(std::path::Path::new("tests/meshes/teapot.obj")).unwrap(),
            Scene::peer_uv_sphere(64, 32).unwrap(),
        ] {
            let mut expected = scene.clone();
            // The mesh path resolves against the scene file's folder: the same one here.
            for o in &mut expected.objects {
                if let Shape::Obj(p) = &o.shape {
                    o.shape = Shape::Obj(std::path::Path::new(&scene.name).parent().unwrap().join(p));
                }
            }
            let again = round_trip(&scene);
            assert_eq!(again.objects, expected.objects);
            assert_eq!(again.lighting.ambient, scene.lighting.ambient);
            assert_eq!(again.camera, scene.camera);
        }
    }

    #[test]
    fn rotations_scales_and_any_matrix_are_written_exactly() {
        let mut scene = Scene::default_scene();
        scene.objects[0].transform = parse::compose(
            DVec3::new(1.0, 2.0, 3.0),
            DVec3::new(30.0, 45.0, 60.0),
            DVec3::new(2.0, 1.0, 0.5),
        );
        scene.objects[1].transform = DMat4::from_cols_array(&[
            1.0, 0.1, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.2, 0.0, 1.0, 0.0, 5.0, 0.0, 0.0, 1.0,
        ]);
        let again = round_trip(&scene);
        assert_eq!(again.objects[0].transform, scene.objects[0].transform);
        assert_eq!(again.objects[1].transform, scene.objects[1].transform);
    }

    #[test]
    fn objects_sharing_a_name_but_not_a_material_get_names_of_their_own() {
        let mut scene = Scene::default_scene();
        scene.objects[1].material_name = "sphere".into();
        let again = round_trip(&scene);
        assert_eq!(again.objects[0].material, scene.objects[0].material);
        assert_eq!(again.objects[1].material, scene.objects[1].material);
        assert_eq!(again.objects[1].material_name, "sphere-2");
    }

    #[test]
    fn every_light_and_attenuation_kind_reads_back() {
        let mut scene = Scene::default_scene();
        let lights = vec![
            Light::point(DVec3::new(1.0, 2.0, 3.0), Rgb::new(0.5, 0.25, 1.0))
                .unwrap()
                .with_attenuation(Attenuation::lecture(1.5, DistanceFrom::Eye).unwrap())
                .unwrap(),
            Light::point(DVec3::new(-1.0, 2.0, 3.0), Rgb::grey(0.5))
                .unwrap()
                .with_attenuation(Attenuation::polynomial(1.0, 0.1, 0.01).unwrap())
                .unwrap(),
        ];
        scene.lighting = Lighting::new(Rgb::new(0.1, 0.2, 0.3), lights)
            .unwrap()
            .with_transmitted(Rgb::grey(0.2))
            .unwrap()
            .with_specular_model(SpecularModel::Blinn);
        let mut conventions = scene.conventions;
        conventions.specular = SpecularModel::Blinn;
        scene.apply_conventions(&conventions);
        scene.viewer = ViewerKind::Infinite;
        assert_eq!(round_trip(&scene), scene);
    }

    #[test]
    fn every_named_set_of_conventions_and_every_single_key_reads_back() {
        let mut sets: Vec<Conventions> = ["lecture", "gl", "glsl"]
            .iter()
            .map(|name| Conventions::named(name).expect("a named set"))
            .collect();
        for key in crate::conventions::KEYS {
            for value in key.values {
                let mut c = Conventions::lecture();
                c.set(key.key, value).expect("a known value");
                sets.push(c);
            }
        }
        for conventions in sets {
            let mut scene = Scene::default_scene();
            scene.apply_conventions(&conventions);
            assert_eq!(round_trip(&scene), scene, "{conventions}");
        }
    }
}
