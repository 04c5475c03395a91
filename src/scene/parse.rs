//! The scene TOML format → [`Scene`], every field validated where it is read.

use super::*;
use crate::conventions::Conventions;
use crate::error::excerpt;
use crate::illum::{Attenuation, DistanceFrom, Light, SpecularModel};
use crate::toml_input::{Document, join};
use std::collections::HashMap;
use toml::Table;

const TOP_KEYS: &[&str] = &[
    "image",
    "camera",
    "lighting",
    "lights",
    "materials",
    "objects",
    "conventions",
];
/// The largest tessellation count accepted for a primitive parameter.
pub const MAX_TESSELLATION: i64 = 4096;
/// The magnitudes an object's scale factors may have: the transform's determinant (their
/// product) then stays a normal, finite number, and so does the normal matrix.
pub const SCALE_RANGE: std::ops::RangeInclusive<f64> = 1e-100..=1e100;

pub(super) fn scene(name: &str, text: &str) -> crate::Result<Scene> {
    let doc = Document::parse(name, text)?;
    let root = &doc.table;
    doc.only_keys(root, "", TOP_KEYS)?;
    let (width, height, background) = image(&doc)?;
    let materials = materials(&doc)?;
    let objects = doc
        .tables(root, "", "objects")?
        .into_iter()
        .enumerate()
        .map(|(i, t)| object(&doc, t, &format!("objects[{i}]"), &materials))
        .collect::<crate::Result<Vec<_>>>()?;
    if objects.is_empty() {
        return Err(doc.error("objects", "a scene needs at least one [[objects]] table"));
    }
    let (camera, viewer) = camera(&doc)?;
    let lighting = lighting(&doc)?;
    let conventions = conventions(&doc, &lighting)?;
    let mut scene = Scene {
        name: name.to_string(),
        width,
        height,
        background,
        camera,
        viewer,
        lighting,
        objects,
        conventions,
    };
    scene.apply_conventions(&conventions);
    Ok(scene)
}

/// The `[conventions]` table (see `docs/conventions.md`): every key of
/// [`crate::conventions::KEYS`], written as in `--conventions` (`true`/`false` as booleans).
/// `lighting.specular_model` is the `specular` convention too; giving both is an error.
fn conventions(doc: &Document, lighting: &Lighting<f64>) -> crate::Result<Conventions> {
    let keys: Vec<&str> = crate::conventions::KEYS.iter().map(|k| k.key).collect();
    let mut c = Conventions::lecture();
    c.specular = lighting.specular_model;
    let Some(t) = section(doc, "conventions", &keys)? else {
        return Ok(c);
    };
    let p = "conventions";
    for (key, value) in t {
        let field = join(p, key);
        let text = match value {
            toml::Value::Boolean(b) => b.to_string(),
            toml::Value::String(s) => s.clone(),
            other => return Err(doc.error(&field, format!("{other} is not a convention's value"))),
        };
        if key == "specular"
            && doc
                .table_or_empty(&doc.table, "", "lighting")?
                .is_some_and(|l| l.contains_key("specular_model"))
        {
            return Err(doc.error(
                &field,
                "give the specular model once: here or as lighting.specular_model",
            ));
        }
        c.set(key, &text).map_err(|e| doc.relocate(&field, e))?;
    }
    Ok(c)
}

fn section<'a>(doc: &'a Document, key: &str, known: &[&str]) -> crate::Result<Option<&'a Table>> {
    let table = doc.table_or_empty(&doc.table, "", key)?;
    if let Some(t) = table {
        doc.only_keys(t, key, known)?;
    }
    Ok(table)
}

fn image(doc: &Document) -> crate::Result<(u32, u32, Rgb<f64>)> {
    let empty = Table::new();
    let t = section(doc, "image", &["width", "height", "background"])?.unwrap_or(&empty);
    let side = |key| {
        doc.integer_or(t, "image", key, 480, 1, MAX_SIZE as i64)
            .map(|v| v as u32)
    };
    let (width, height) = (side("width")?, side("height")?);
    if let Some(problem) = crate::limits::image_size_problem(width.into(), height.into()) {
        return Err(doc.error("image", problem));
    }
    let background = doc.colour_or(t, "image", "background", [0.2, 0.25, 0.31])?;
    Ok((width, height, Rgb::from_channels(background)))
}

fn camera(doc: &Document) -> crate::Result<(CameraSpec, ViewerKind)> {
    let known = [
        "eye",
        "target",
        "up",
        "projection",
        "fov_y",
        "height",
        "near",
        "far",
        "viewer",
    ];
    let empty = Table::new();
    let t = section(doc, "camera", &known)?.unwrap_or(&empty);
    let p = "camera";
    let look_at = match (t.get("eye"), t.get("target")) {
        (None, None) => None,
        (Some(_), Some(_)) => {
            let v = |key| doc.vector(t, p, key).map(DVec3::from_array);
            let position = |key| {
                let at = doc.vector(t, p, key)?;
                match crate::limits::coordinate_problem(at) {
                    Some(problem) => Err(doc.error(&join(p, key), problem)),
                    None => Ok(DVec3::from_array(at)),
                }
            };
            let up = if t.contains_key("up") { v("up")? } else { DVec3::Y };
            Some((position("eye")?, position("target")?, up))
        }
        _ => {
            return Err(doc.error(
                p,
                "give both eye and target, or neither (the camera then frames the scene)",
            ));
        }
    };
    let projection = match doc.string_or(t, p, "projection", "perspective")? {
        "perspective" => {
            let fov = doc.number_or(t, p, "fov_y", 45.0)?;
            if !(fov > 0.0 && fov < 180.0) {
                return Err(doc.error(
                    &join(p, "fov_y"),
                    format!("{fov} is not an angle in (0, 180) degrees"),
                ));
            }
            ProjectionKind::Perspective { fov_y_degrees: fov }
        }
        "orthographic" => {
            let height = doc.number(t, p, "height")?;
            if height <= 0.0 {
                return Err(doc.error(
                    &join(p, "height"),
                    format!("{height} is not a positive view height"),
                ));
            }
            ProjectionKind::Orthographic { height }
        }
        other => {
            return Err(doc.error(
                &join(p, "projection"),
                format!("`{}`: expected perspective or orthographic", excerpt(other)),
            ));
        }
    };
    let near_far = match (t.get("near"), t.get("far")) {
        (None, None) => None,
        (Some(_), Some(_)) => {
            let (near, far) = (doc.number(t, p, "near")?, doc.number(t, p, "far")?);
            if !(near > 0.0 && far > near) {
                return Err(doc.error(
                    &join(p, "near"),
                    format!("near {near}, far {far}: expected 0 < near < far"),
                ));
            }
            Some((near, far))
        }
        _ => return Err(doc.error(p, "give both near and far, or neither")),
    };
    let viewer = match doc.string_or(t, p, "viewer", "local")? {
        "local" => ViewerKind::Local,
        "infinite" => ViewerKind::Infinite,
        other => {
            return Err(doc.error(
                &join(p, "viewer"),
                format!("`{}`: expected local or infinite", excerpt(other)),
            ));
        }
    };
    Ok((
        CameraSpec {
            look_at,
            projection,
            near_far,
        },
        viewer,
    ))
}

fn lighting(doc: &Document) -> crate::Result<Lighting<f64>> {
    let empty = Table::new();
    let t = section(doc, "lighting", &["ambient", "specular_model", "transmitted"])?.unwrap_or(&empty);
    let p = "lighting";
    let lights = doc
        .tables(&doc.table, "", "lights")?
        .into_iter()
        .enumerate()
        .map(|(i, t)| light(doc, t, &format!("lights[{i}]")))
        .collect::<crate::Result<Vec<_>>>()?;
    let ambient = Rgb::from_channels(doc.colour_or(t, p, "ambient", [1.0; 3])?);
    let mut lighting = Lighting::new(ambient, lights).map_err(|e| doc.relocate(&join(p, "ambient"), e))?;
    if t.contains_key("transmitted") {
        let it = Rgb::from_channels(doc.colour_or(t, p, "transmitted", [0.0; 3])?);
        lighting = lighting
            .with_transmitted(it)
            .map_err(|e| doc.relocate(&join(p, "transmitted"), e))?;
    }
    let model = match doc.string_or(t, p, "specular_model", "phong")? {
        "phong" => SpecularModel::Phong,
        "blinn" => SpecularModel::Blinn,
        other => {
            return Err(doc.error(
                &join(p, "specular_model"),
                format!("`{}`: expected phong or blinn", excerpt(other)),
            ));
        }
    };
    Ok(lighting.with_specular_model(model))
}

fn light(doc: &Document, t: &Table, p: &str) -> crate::Result<Light<f64>> {
    let kind = doc.string_or(t, p, "type", "directional")?;
    // each type knows its own keys: a point light's `direction` is refused, not ignored
    let (own, foreign) = match kind {
        "directional" => ("direction", "position"),
        "point" => ("position", "direction"),
        other => {
            return Err(doc.error(
                &join(p, "type"),
                format!("`{}`: expected directional or point", excerpt(other)),
            ));
        }
    };
    if t.contains_key(foreign) {
        return Err(doc.error(
            &join(p, foreign),
            format!("a {kind} light has a {own}, not a {foreign}"),
        ));
    }
    doc.only_keys(t, p, &["type", own, "intensity", "attenuation"])?;
    let intensity = Rgb::from_channels(doc.colour_or(t, p, "intensity", [1.0; 3])?);
    let at = join(p, own);
    let vector = doc.vector(t, p, own)?;
    let light = if kind == "point" {
        if let Some(problem) = crate::limits::coordinate_problem(vector) {
            return Err(doc.error(&at, problem));
        }
        Light::point(DVec3::from_array(vector), intensity)
    } else {
        Light::directional(DVec3::from_array(vector), intensity)
    }
    .map_err(|e| doc.relocate(&at, e))?;
    let Some(a) = doc.table_or_empty(t, p, "attenuation")? else {
        return Ok(light);
    };
    let ap = join(p, "attenuation");
    let kind = doc.string(a, &ap, "kind")?;
    // each rule knows its own keys: `k` under `kind = "polynomial"` is refused, not ignored
    match kind {
        "none" => doc.only_keys(a, &ap, &["kind"])?,
        "lecture" => doc.only_keys(a, &ap, &["kind", "k", "from"])?,
        "polynomial" => doc.only_keys(a, &ap, &["kind", "constant", "linear", "quadratic"])?,
        _ => {}
    }
    let rule = match kind {
        "none" => Ok(Attenuation::None),
        "lecture" => {
            let from = match doc.string_or(a, &ap, "from", "light")? {
                "light" => DistanceFrom::Light,
                "eye" => DistanceFrom::Eye,
                other => {
                    return Err(doc.error(
                        &join(&ap, "from"),
                        format!("`{}`: expected light or eye", excerpt(other)),
                    ));
                }
            };
            Attenuation::lecture(doc.number(a, &ap, "k")?, from)
        }
        "polynomial" => Attenuation::polynomial(
            doc.number_or(a, &ap, "constant", 1.0)?,
            doc.number_or(a, &ap, "linear", 0.0)?,
            doc.number_or(a, &ap, "quadratic", 0.0)?,
        ),
        other => {
            return Err(doc.error(
                &join(&ap, "kind"),
                format!("`{}`: expected none, lecture or polynomial", excerpt(other)),
            ));
        }
    }
    .map_err(|e| doc.relocate(&ap, e))?;
    light.with_attenuation(rule).map_err(|e| doc.relocate(&ap, e))
}

fn materials(doc: &Document) -> crate::Result<HashMap<String, Material<f64>>> {
    let mut out = HashMap::new();
    let Some(t) = doc.table_or_empty(&doc.table, "", "materials")? else {
        return Ok(out);
    };
    for (name, value) in t {
        let p = format!("materials.{name}");
        let toml::Value::Table(m) = value else {
            return Err(doc.error(&p, "expected a table with ka, kd, ks, n"));
        };
        doc.only_keys(m, &p, &["ka", "kd", "ks", "n", "kt"])?;
        let c = |key, default| doc.colour_or(m, &p, key, default).map(Rgb::from_channels);
        let material = Material::new(
            c("ka", [0.1; 3])?,
            c("kd", [0.7; 3])?,
            c("ks", [0.5; 3])?,
            doc.number_or(m, &p, "n", 32.0)?,
        )
        .and_then(|mat| mat.with_transmission(Rgb::from_channels(doc.colour_or(m, &p, "kt", [0.0; 3])?)))
        .map_err(|e| doc.relocate(&p, e))?;
        out.insert(name.clone(), material);
    }
    Ok(out)
}

const OBJECT_KEYS: &[&str] = &[
    "primitive",
    "mesh",
    "material",
    "translate",
    "scale",
    "rotate",
    "stacks",
    "slices",
    "level",
    "divisions",
    "size",
    "caps",
    "ridges",
    "depth",
    "normals",
    "crease_angle",
    "weld",
    "file_normals",
    "matrix",
];

fn object(
    doc: &Document,
    t: &Table,
    p: &str,
    materials: &HashMap<String, Material<f64>>,
) -> crate::Result<Object> {
    doc.only_keys(t, p, OBJECT_KEYS)?;
    let count = |key, default| {
        doc.integer_or(t, p, key, default, 1, MAX_TESSELLATION)
            .map(|v| v as u32)
    };
    let shape = match (t.get("primitive"), t.get("mesh")) {
        (Some(_), Some(_)) => return Err(doc.error(p, "give primitive or mesh, not both")),
        (None, None) => return Err(doc.error(p, "give primitive = \"…\" or mesh = \"file.obj\"")),
        (None, Some(_)) => {
            let file = doc.string(t, p, "mesh")?;
            let base = std::path::Path::new(&doc.name)
                .parent()
                .unwrap_or(std::path::Path::new(""));
            Shape::Obj(base.join(file))
        }
        (Some(_), None) => match doc.string(t, p, "primitive")? {
            "uv_sphere" => Shape::UvSphere {
                stacks: count("stacks", 16)?,
                slices: count("slices", 32)?,
            },
            "icosphere" => Shape::Icosphere {
                level: doc.integer_or(t, p, "level", 2, 0, 7)? as u32,
            },
            "plane" => Shape::Plane {
                divisions: count("divisions", 1)?,
                size: positive(doc, t, p, "size", 2.0)?,
            },
            "cylinder" => Shape::Cylinder {
                slices: count("slices", 32)?,
                stacks: count("stacks", 1)?,
                caps: doc.boolean_or(t, p, "caps", true)?,
            },
            "corrugated" => Shape::Corrugated {
                ridges: count("ridges", 8)?,
                depth: positive(doc, t, p, "depth", 0.25)?,
            },
            other => {
                return Err(doc.error(
                    &join(p, "primitive"),
                    format!(
                        "`{}`: expected uv_sphere, icosphere, plane, cylinder or corrugated",
                        excerpt(other)
                    ),
                ));
            }
        },
    };
    let material_name = doc.string(t, p, "material")?.to_string();
    let material = *materials.get(&material_name).ok_or_else(|| {
        let mut known: Vec<_> = materials.keys().cloned().collect();
        known.sort();
        doc.error(
            &join(p, "material"),
            format!(
                "no material `{}` (defined: {})",
                excerpt(&material_name),
                known.join(", ")
            ),
        )
    })?;
    let normals = normals(doc, t, p, &shape)?;
    Ok(Object {
        shape,
        material_name,
        material,
        transform: transform(doc, t, p)?,
        normals,
    })
}

fn positive(doc: &Document, t: &Table, p: &str, key: &str, default: f64) -> crate::Result<f64> {
    let v = doc.number_or(t, p, key, default)?;
    if v > 0.0 {
        Ok(v)
    } else {
        Err(doc.error(&join(p, key), format!("{v} is not a positive number")))
    }
}

/// translate · rotate (z, y, x Euler angles in degrees, applied x first) · scale, or the
/// `matrix` given whole (4 rows of 4, the last `[0, 0, 0, 1]`, invertible).
fn transform(doc: &Document, t: &Table, p: &str) -> crate::Result<DMat4> {
    if let Some(m) = t.get("matrix") {
        if ["translate", "rotate", "scale"]
            .iter()
            .any(|k| t.contains_key(*k))
        {
            return Err(doc.error(
                &join(p, "matrix"),
                "give matrix, or translate / rotate / scale, not both",
            ));
        }
        return matrix(doc, m, &join(p, "matrix"));
    }
    let translate = match t.get("translate") {
        Some(v) => {
            let translate = doc.vector_value(v, &join(p, "translate"))?;
            if let Some(problem) = crate::limits::coordinate_problem(translate) {
                return Err(doc.error(&join(p, "translate"), problem));
            }
            DVec3::from_array(translate)
        }
        None => DVec3::ZERO,
    };
    let scale = match t.get("scale") {
        Some(toml::Value::Array(_)) => DVec3::from_array(doc.vector(t, p, "scale")?),
        Some(v) => DVec3::splat(doc.number_value(v, &join(p, "scale"))?),
        None => DVec3::ONE,
    };
    if scale.to_array().contains(&0.0) {
        return Err(doc.error(
            &join(p, "scale"),
            "a zero scale flattens the object (its normals are undefined)",
        ));
    }
    if let Some(s) = scale
        .to_array()
        .into_iter()
        .find(|s| !SCALE_RANGE.contains(&s.abs()))
    {
        return Err(doc.error(
            &join(p, "scale"),
            format!(
                "{s:e} is not allowed, expected a factor of magnitude {:e} to {:e}",
                SCALE_RANGE.start(),
                SCALE_RANGE.end()
            ),
        ));
    }
    let rotate = match t.get("rotate") {
        Some(v) => DVec3::from_array(doc.vector_value(v, &join(p, "rotate"))?),
        None => DVec3::ZERO,
    };
    Ok(compose(translate, rotate, scale))
}

/// translate · rotate (degrees about x, then y, then z) · scale.
pub(super) fn compose(translate: DVec3, rotate_degrees: DVec3, scale: DVec3) -> DMat4 {
    let rotation = glam::DQuat::from_euler(
        glam::EulerRot::ZYX,
        rotate_degrees.z.to_radians(),
        rotate_degrees.y.to_radians(),
        rotate_degrees.x.to_radians(),
    );
    DMat4::from_scale_rotation_translation(scale, rotation, translate)
}

fn matrix(doc: &Document, value: &toml::Value, p: &str) -> crate::Result<DMat4> {
    let shape = || doc.error(p, "expected 4 rows of 4 numbers");
    let toml::Value::Array(rows) = value else {
        return Err(shape());
    };
    if rows.len() != 4 {
        return Err(shape());
    }
    let mut m = [[0.0; 4]; 4];
    for (r, row) in rows.iter().enumerate() {
        let toml::Value::Array(cells) = row else {
            return Err(shape());
        };
        if cells.len() != 4 {
            return Err(shape());
        }
        for (c, cell) in cells.iter().enumerate() {
            m[r][c] = doc.number_value(cell, &format!("{p}[{r}][{c}]"))?;
        }
    }
    if m[3] != [0.0, 0.0, 0.0, 1.0] {
        return Err(doc.error(p, "the last row must be [0, 0, 0, 1] (an affine transform)"));
    }
    let matrix = DMat4::from_cols_array_2d(&m).transpose();
    let determinant = matrix.determinant();
    if !(determinant.is_finite() && determinant != 0.0) {
        return Err(doc.error(p, "the matrix is singular (its normals are undefined)"));
    }
    Ok(matrix)
}

fn normals(doc: &Document, t: &Table, p: &str, shape: &Shape) -> crate::Result<NormalOptions> {
    let source = match doc.string_or(t, p, "normals", "uniform")? {
        "uniform" => VertexNormals::Averaged(NormalWeighting::Uniform),
        "area" => VertexNormals::Averaged(NormalWeighting::Area),
        "angle" => VertexNormals::Averaged(NormalWeighting::Angle),
        "exact" if !matches!(shape, Shape::Obj(_)) => VertexNormals::Exact,
        other => {
            return Err(doc.error(
                &join(p, "normals"),
                format!(
                    "`{}`: expected uniform, area, angle or (for primitives) exact",
                    excerpt(other)
                ),
            ));
        }
    };
    let crease_angle = match t.get("crease_angle") {
        None => None,
        Some(v) => {
            let a = doc.number_value(v, &join(p, "crease_angle"))?;
            if !(0.0..=180.0).contains(&a) {
                return Err(doc.error(
                    &join(p, "crease_angle"),
                    format!("{a} is not an angle in [0, 180] degrees"),
                ));
            }
            Some(a)
        }
    };
    Ok(NormalOptions {
        source,
        crease_angle,
        weld: doc.boolean_or(t, p, "weld", false)?,
        keep_file_normals: doc.boolean_or(t, p, "file_normals", true)?,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_default_scene_parses_to_a_sphere_over_a_floor_lit_from_the_left() {
        let s = Scene::default_scene();
        assert_eq!(s.objects.len(), 2);
        assert!(matches!(s.objects[0].shape, Shape::UvSphere { .. }));
        assert!(matches!(s.objects[1].shape, Shape::Plane { .. }));
        let crate::illum::LightSource::Directional { towards } = s.lighting.lights[0].source() else {
            panic!()
        };
        assert!(towards.x < 0.0, "lit from the left");
    }

    fn error_of(text: &str) -> String {
        Scene::parse("bad.toml", text).unwrap_err().to_string()
    }

    const OBJECT: &str = "[materials.m]\nkd = 0.5\n[[objects]]\nprimitive = \"plane\"\nmaterial = \"m\"\n";

    #[test]
    fn bad_scenes_name_the_file_line_and_field() {
        let e = error_of(&format!("[image]\nwidth = 0\n{OBJECT}"));
        assert!(e.starts_with("bad.toml:2: image.width"), "{e}");
        let e = error_of(&format!("[image]\nwidth = 100000\n{OBJECT}"));
        assert!(e.contains("out of range"), "{e}");
        let e = error_of("[materials.m]\nkd = -0.5\n[[objects]]\nprimitive = \"plane\"\nmaterial = \"m\"\n");
        assert!(e.starts_with("bad.toml:2: materials.m.kd"), "{e}");
        let e = error_of("[[objects]]\nprimitive = \"plane\"\nmaterial = \"nope\"\n");
        assert!(e.starts_with("bad.toml:3: objects[0].material"), "{e}");
        let e = error_of(&format!("[[lights]]\ndirection = [0, 0, 0]\n{OBJECT}"));
        assert!(
            e.starts_with("bad.toml:2: lights[0].direction") && e.contains("zero-length"),
            "{e}"
        );
        let e = error_of(&format!("[camera]\nfov_y = \"nan\"\n{OBJECT}"));
        assert!(e.starts_with("bad.toml:2: camera.fov_y"), "{e}");
        let e = error_of(&format!("[camera]\ncolour = 3\n{OBJECT}"));
        assert!(e.contains("unknown key"), "{e}");
        let e = error_of("[[objects]]\nprimitive = \"uv_sphere\"\nstacks = 1000000000\nmaterial = \"m\"\n");
        assert!(e.starts_with("bad.toml:3: objects[0].stacks"), "{e}");
    }

    #[test]
    fn lights_read_attenuation_rules() {
        let text = format!(
            "[[lights]]\ntype = \"point\"\nposition = [0, 2, 0]\nattenuation = {{ kind = \"lecture\", k = 1 }}\n{OBJECT}"
        );
        let s = Scene::parse("s.toml", &text).unwrap();
        assert!(matches!(
            s.lighting.lights[0].attenuation(),
            Attenuation::Lecture { .. }
        ));
        let e = error_of(&format!(
            "[[lights]]\ndirection = [0, 1, 0]\nattenuation = {{ kind = \"polynomial\", quadratic = 1 }}\n{OBJECT}"
        ));
        assert!(
            e.starts_with("bad.toml:3: lights[0].attenuation") && e.contains("no distance"),
            "{e}"
        );
    }
}
