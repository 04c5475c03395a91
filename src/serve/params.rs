//! A request's query string → a validated [`View`]: what to draw and how, in the terms of
//! the library's own configuration types (`RenderOptions`, `Material`, `Lighting`).
//!
//! In: the query's `name=value` pairs (repeated names kept in order: `light`, `ip`,
//! `attenuation`). Out: a [`View`], or an [`ApiError`] with status 400 naming the parameter.
//! Values are read as `shadelab eval` reads its flags (numbers as expressions, `r,g,b`
//! colours, lights as `DIR` or `at:X,Y,Z`, attenuation rules): the parameter names are the
//! flags' without the dashes. The list of parameters is in `docs/serve.md`.
//!
//! Invariant: an unknown parameter is an error (a typo is not silently ignored).

use super::ApiError;
use crate::error::Error;
use crate::expr::{parse_number, parse_scalar_or_triple};
use crate::illum::spec::{
    attenuation_spec, check_per_light, for_light, light_spec, parse_attenuation, parse_light,
};
use crate::illum::{Attenuation, Light, Material, SpecularModel};
use crate::math::Rgb;
use crate::raster::Interpolation;
use crate::render::{Precision, RenderOptions};
use crate::scene::{Scene, Shape, ViewerKind};
use crate::shading::{FlatRule, ShadingModel};

/// Every parameter a request may carry.
pub const PARAMETERS: &[&str] = &[
    "object",
    "tessellation",
    "width",
    "height",
    "model",
    "precision",
    "interpolation",
    "flat",
    "ka",
    "kd",
    "ks",
    "n",
    "ia",
    "light",
    "ip",
    "attenuation",
    "specular",
    "viewer",
    "wireframe",
    "normals",
    "overlay",
    "fix",
    "x",
    "y",
    "incidence",
];

/// The largest image side the server renders.
pub const MAX_SIDE: u32 = 2048;
/// The smallest.
pub const MIN_SIDE: u32 = 16;
/// The largest UV-sphere tessellation (stacks; slices are twice as many).
pub const MAX_TESSELLATION: u32 = 256;
/// At most this many lights.
pub const MAX_LIGHTS: usize = 8;

/// What the picture shows.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Model {
    Shaded(ShadingModel),
    /// The analytic reference (exact surfaces, ray cast per pixel).
    Reference,
    /// Flat, Gouraud, Phong and (where it exists) the reference side by side.
    All,
}

impl Model {
    pub fn name(self) -> &'static str {
        match self {
            Model::Shaded(m) => m.name(),
            Model::Reference => "reference",
            Model::All => "all",
        }
    }
}

/// Normals drawn over the picture.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum NormalsOverlay {
    None,
    Vertex,
    Face,
}

/// A measured artefact drawn over the picture.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Artefact {
    None,
    /// |model − reference| per pixel.
    Error,
    /// The bands the centre–surround model predicts.
    MachBands,
    /// Gouraud's missed and oversized highlights.
    Highlights,
    /// T-vertices and the seams along their edges.
    TJunctions,
}

/// The T-junction fix applied to the meshes before drawing.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Fix {
    None,
    Subdivide,
    Ghost,
}

/// One light as the request wrote it: the text is kept so that the breakdown's `eval`
/// command line repeats it exactly.
#[derive(Clone, Debug, PartialEq)]
pub struct LightInput {
    pub spec: String,
    pub intensity: Rgb<f64>,
    pub intensity_text: String,
    pub attenuation: Attenuation<f64>,
    pub attenuation_text: String,
    pub light: Light<f64>,
}

/// A validated request.
#[derive(Clone, Debug, PartialEq)]
pub struct View {
    /// `default`, `sphere`, `scene:NAME`, `mesh:NAME` or `upload:ID` (checked against the
    /// catalogue when the scene is built).
    pub object: String,
    pub tessellation: Option<u32>,
    pub size: Option<(u32, u32)>,
    pub model: Model,
    pub options: RenderOptions,
    /// Overrides of the first object's material, each as given.
    pub ka: Option<Rgb<f64>>,
    pub kd: Option<Rgb<f64>>,
    pub ks: Option<Rgb<f64>>,
    pub n: Option<f64>,
    /// Overrides of the scene's lighting.
    pub ambient: Option<Rgb<f64>>,
    pub lights: Option<Vec<LightInput>>,
    pub specular: Option<SpecularModel>,
    pub viewer: Option<ViewerKind>,
    pub wireframe: bool,
    pub normals: NormalsOverlay,
    pub overlay: Artefact,
    pub fix: Fix,
    pub pixel: Option<(u32, u32)>,
    /// The polar diagram's angle of incidence, degrees from the normal.
    pub incidence: f64,
}

/// The query's pairs, with lookups that name the parameter in every error.
pub struct Params<'a> {
    pairs: &'a [(String, String)],
}

fn bad(parameter: &str, error: Error) -> ApiError {
    ApiError::bad_request(parameter, error.to_string())
}

fn bad_text(parameter: &str, message: impl Into<String>) -> ApiError {
    ApiError::bad_request(parameter, format!("{parameter}: {}", message.into()))
}

impl<'a> Params<'a> {
    pub fn new(pairs: &'a [(String, String)]) -> Result<Self, ApiError> {
        if let Some((name, _)) = pairs.iter().find(|(n, _)| !PARAMETERS.contains(&n.as_str())) {
            return Err(bad_text(
                name,
                format!("unknown parameter (known: {})", PARAMETERS.join(", ")),
            ));
        }
        for (name, _) in pairs {
            let repeatable = matches!(name.as_str(), "light" | "ip" | "attenuation");
            if !repeatable && pairs.iter().filter(|(n, _)| n == name).count() > 1 {
                return Err(bad_text(name, "given more than once"));
            }
        }
        Ok(Params { pairs })
    }

    fn get(&self, name: &str) -> Option<&'a str> {
        self.pairs
            .iter()
            .find(|(n, _)| n == name)
            .map(|(_, v)| v.as_str())
    }

    fn all(&self, name: &str) -> Vec<&'a str> {
        self.pairs
            .iter()
            .filter(|(n, _)| n == name)
            .map(|(_, v)| v.as_str())
            .collect()
    }

    fn number(&self, name: &str) -> Result<Option<f64>, ApiError> {
        self.get(name)
            .map(|v| parse_number(v, name).map_err(|e| bad(name, e)))
            .transpose()
    }

    fn integer(&self, name: &str, low: u32, high: u32) -> Result<Option<u32>, ApiError> {
        let Some(text) = self.get(name) else {
            return Ok(None);
        };
        match text.trim().parse::<u32>() {
            Ok(v) if (low..=high).contains(&v) => Ok(Some(v)),
            _ => Err(bad_text(
                name,
                format!("`{text}` is not a whole number from {low} to {high}"),
            )),
        }
    }

    fn colour(&self, name: &str) -> Result<Option<Rgb<f64>>, ApiError> {
        self.get(name).map(|v| colour(v, name)).transpose()
    }

    fn choice<T: Copy>(&self, name: &str, choices: &[(&str, T)], default: T) -> Result<T, ApiError> {
        let Some(text) = self.get(name) else {
            return Ok(default);
        };
        choices
            .iter()
            .find(|(n, _)| *n == text)
            .map(|&(_, v)| v)
            .ok_or_else(|| {
                let names: Vec<&str> = choices.iter().map(|(n, _)| *n).collect();
                bad_text(name, format!("`{text}`: expected {}", names.join(", ")))
            })
    }

    fn flag(&self, name: &str) -> Result<bool, ApiError> {
        self.choice(
            name,
            &[("0", false), ("1", true), ("false", false), ("true", true)],
            false,
        )
    }
}

/// A colour or coefficient, scalar or `r,g,b`, every channel ≥ 0.
fn colour(text: &str, name: &str) -> Result<Rgb<f64>, ApiError> {
    let c = parse_scalar_or_triple(text, name).map_err(|e| bad(name, e))?;
    match c.iter().find(|v| **v < 0.0) {
        Some(&v) => Err(bad(name, Error::number(name, v, "a finite number ≥ 0"))),
        None => Ok(Rgb::from_channels(c)),
    }
}

/// The lights: `light` repeated, with `ip` and `attenuation` once for all or once per light.
fn lights(p: &Params<'_>) -> Result<Option<Vec<LightInput>>, ApiError> {
    let specs = p.all("light");
    let (ips, rules) = (p.all("ip"), p.all("attenuation"));
    if specs.is_empty() {
        if let Some(name) = [("ip", &ips), ("attenuation", &rules)]
            .iter()
            .find(|(_, v)| !v.is_empty())
        {
            return Err(bad_text(name.0, "given without any `light`"));
        }
        return Ok(None);
    }
    if specs.len() > MAX_LIGHTS {
        return Err(bad_text(
            "light",
            format!("{} lights: at most {MAX_LIGHTS}", specs.len()),
        ));
    }
    for (name, values) in [("ip", &ips), ("attenuation", &rules)] {
        check_per_light(values.len(), specs.len(), name).map_err(|e| bad(name, e))?;
    }
    let pick = |values: &[&str], i: usize, default: &str| for_light(values, i).unwrap_or(default).to_string();
    specs
        .iter()
        .enumerate()
        .map(|(i, &spec)| {
            let intensity_text = pick(&ips, i, "1");
            let intensity = colour(&intensity_text, "ip")?;
            let attenuation_text = pick(&rules, i, "none");
            let attenuation =
                parse_attenuation(&attenuation_text, "attenuation").map_err(|e| bad("attenuation", e))?;
            let light = parse_light(spec, intensity, Attenuation::None, "light", "attenuation")
                .map_err(|e| bad("light", e))?
                .with_attenuation(attenuation)
                .map_err(|e| bad("attenuation", e))?;
            Ok(LightInput {
                spec: spec.to_string(),
                intensity,
                intensity_text,
                attenuation,
                attenuation_text,
                light,
            })
        })
        .collect::<Result<Vec<_>, _>>()
        .map(Some)
}

impl View {
    /// Reads and validates the query's pairs.
    pub fn parse(pairs: &[(String, String)]) -> Result<View, ApiError> {
        let p = Params::new(pairs)?;
        let model = p.choice(
            "model",
            &[
                ("flat", Model::Shaded(ShadingModel::Flat)),
                ("gouraud", Model::Shaded(ShadingModel::Gouraud)),
                ("phong", Model::Shaded(ShadingModel::Phong)),
                ("reference", Model::Reference),
                ("all", Model::All),
            ],
            Model::Shaded(ShadingModel::Phong),
        )?;
        let mut options = RenderOptions::new(match model {
            Model::Shaded(m) => m,
            _ => ShadingModel::Phong,
        });
        options.precision = p.choice(
            "precision",
            &[("f64", Precision::F64), ("f32", Precision::F32)],
            Precision::F64,
        )?;
        options.interpolation = p.choice(
            "interpolation",
            &[
                ("linear", Interpolation::ScreenLinear),
                ("perspective", Interpolation::PerspectiveCorrect),
            ],
            Interpolation::ScreenLinear,
        )?;
        options.flat_rule = p.choice(
            "flat",
            &[
                ("centre", FlatRule::Centre),
                ("provoking", FlatRule::ProvokingVertex),
            ],
            FlatRule::Centre,
        )?;
        let size = match (
            p.integer("width", MIN_SIDE, MAX_SIDE)?,
            p.integer("height", MIN_SIDE, MAX_SIDE)?,
        ) {
            (None, None) => None,
            (Some(w), Some(h)) => Some((w, h)),
            (Some(_), None) => return Err(bad_text("height", "give width and height together")),
            (None, Some(_)) => return Err(bad_text("width", "give width and height together")),
        };
        let n = p.number("n")?;
        if let Some(n) = n {
            // Validated with the other coefficients by Material::new; its range stated here.
            if n < 0.0 {
                return Err(bad("n", Error::number("n", n, "a finite number ≥ 0")));
            }
        }
        let pixel = match (p.get("x"), p.get("y")) {
            (None, None) => None,
            (Some(_), Some(_)) => Some((
                p.integer("x", 0, MAX_SIDE - 1)?.unwrap_or(0),
                p.integer("y", 0, MAX_SIDE - 1)?.unwrap_or(0),
            )),
            (Some(_), None) => return Err(bad_text("y", "give x and y together")),
            (None, Some(_)) => return Err(bad_text("x", "give x and y together")),
        };
        let incidence = p.number("incidence")?.unwrap_or(45.0);
        if !(0.0..=90.0).contains(&incidence) {
            return Err(bad_text(
                "incidence",
                format!("{incidence} is not an angle from 0 to 90 degrees"),
            ));
        }
        let view = View {
            object: p.get("object").unwrap_or("default").to_string(),
            tessellation: p.integer("tessellation", 2, MAX_TESSELLATION)?,
            size,
            model,
            options,
            ka: p.colour("ka")?,
            kd: p.colour("kd")?,
            ks: p.colour("ks")?,
            n,
            ambient: p.colour("ia")?,
            lights: lights(&p)?,
            specular: match p.get("specular") {
                None => None,
                Some(_) => Some(p.choice(
                    "specular",
                    &[("phong", SpecularModel::Phong), ("blinn", SpecularModel::Blinn)],
                    SpecularModel::Phong,
                )?),
            },
            viewer: match p.get("viewer") {
                None => None,
                Some(_) => Some(p.choice(
                    "viewer",
                    &[("local", ViewerKind::Local), ("infinite", ViewerKind::Infinite)],
                    ViewerKind::Local,
                )?),
            },
            wireframe: p.flag("wireframe")?,
            normals: p.choice(
                "normals",
                &[
                    ("none", NormalsOverlay::None),
                    ("vertex", NormalsOverlay::Vertex),
                    ("face", NormalsOverlay::Face),
                ],
                NormalsOverlay::None,
            )?,
            overlay: p.choice(
                "overlay",
                &[
                    ("none", Artefact::None),
                    ("error", Artefact::Error),
                    ("mach", Artefact::MachBands),
                    ("highlight", Artefact::Highlights),
                    ("tjunction", Artefact::TJunctions),
                ],
                Artefact::None,
            )?,
            fix: p.choice(
                "fix",
                &[
                    ("none", Fix::None),
                    ("subdivide", Fix::Subdivide),
                    ("ghost", Fix::Ghost),
                ],
                Fix::None,
            )?,
            pixel,
            incidence,
        };
        Ok(view)
    }

    /// The material of the first object: the scene's, with the request's overrides.
    pub fn material(&self, scene: &Material<f64>) -> Result<Material<f64>, ApiError> {
        Material::new(
            self.ka.unwrap_or(scene.ambient()),
            self.kd.unwrap_or(scene.diffuse()),
            self.ks.unwrap_or(scene.specular()),
            self.n.unwrap_or(scene.shininess()),
        )
        .and_then(|m| m.with_transmission(scene.transmission()))
        .map_err(|e| {
            let parameter = match &e {
                Error::InvalidNumber { field, .. } => field.replace("k_", "k"),
                _ => "n".into(),
            };
            bad(&parameter, e)
        })
    }
}

/// A colour as a parameter value: `v` when grey, `r,g,b` otherwise.
fn colour_text(c: Rgb<f64>) -> String {
    if c.is_grey() {
        format!("{:?}", c.r)
    } else {
        format!("{:?},{:?},{:?}", c.r, c.g, c.b)
    }
}

/// The parameters that reproduce an object's own scene (what the page starts from when the
/// object is chosen), as JSON: `object`, `width`, `height`, `tessellation`, `ka`, `kd`, `ks`,
/// `n`, `ia`, `specular`, `viewer`, `lights` (`light`, `ip`, `attenuation` each), and
/// `reference` (whether the analytic reference exists for it).
pub fn defaults(object: &str, scene: &Scene, reference: bool) -> serde_json::Value {
    let m = &scene.objects[0].material;
    let tessellation = scene.objects.iter().find_map(|o| match o.shape {
        Shape::UvSphere { stacks, .. } => Some(stacks),
        _ => None,
    });
    let lights: Vec<serde_json::Value> = scene
        .lighting
        .lights
        .iter()
        .map(|l| {
            serde_json::json!({
                "light": light_spec(l),
                "ip": colour_text(l.intensity()),
                "attenuation": attenuation_spec(l.attenuation()),
            })
        })
        .collect();
    serde_json::json!({
        "object": object,
        "width": scene.width,
        "height": scene.height,
        "tessellation": tessellation,
        "material_of": scene.objects[0].material_name,
        "ka": colour_text(m.ambient()),
        "kd": colour_text(m.diffuse()),
        "ks": colour_text(m.specular()),
        "n": format!("{:?}", m.shininess()),
        "ia": colour_text(scene.lighting.ambient),
        "specular": match scene.lighting.specular_model { SpecularModel::Phong => "phong", SpecularModel::Blinn => "blinn" },
        "viewer": match scene.viewer { ViewerKind::Local => "local", ViewerKind::Infinite => "infinite" },
        "lights": lights,
        "reference": reference,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(query: &[(&str, &str)]) -> Result<View, ApiError> {
        let pairs: Vec<(String, String)> = query
            .iter()
            .map(|(a, b)| (a.to_string(), b.to_string()))
            .collect();
        View::parse(&pairs)
    }

    fn error(query: &[(&str, &str)]) -> (String, String) {
        let e = parse(query).unwrap_err();
        (e.parameter.clone().unwrap_or_default(), e.message)
    }

    #[test]
    fn an_empty_query_is_the_default_scene_in_phong() {
        let v = parse(&[]).unwrap();
        assert_eq!(v.object, "default");
        assert_eq!(v.model, Model::Shaded(ShadingModel::Phong));
        assert_eq!(v.lights, None);
    }

    #[test]
    fn lights_take_intensities_and_rules_once_or_per_light() {
        let v = parse(&[
            ("light", "-1,0.9,0.6"),
            ("light", "at:1.5,2.5,-1.5"),
            ("ip", "0.85"),
            ("ip", "0.6,0.5,0.4"),
            ("attenuation", "none"),
            ("attenuation", "lecture:1"),
        ])
        .unwrap();
        let lights = v.lights.unwrap();
        assert_eq!(lights.len(), 2);
        assert_eq!(lights[1].intensity, Rgb::new(0.6, 0.5, 0.4));
        assert!(matches!(lights[1].attenuation, Attenuation::Lecture { .. }));
    }

    #[test]
    fn every_bad_value_names_its_parameter() {
        for (query, parameter) in [
            (vec![("kd", "-1")], "kd"),
            (vec![("kd", "red")], "kd"),
            (vec![("n", "-2")], "n"),
            (vec![("model", "toon")], "model"),
            (vec![("width", "100000"), ("height", "10")], "width"),
            (vec![("width", "100")], "height"),
            (vec![("light", "0,0,0")], "light"),
            (
                vec![("light", "0,1,0"), ("attenuation", "lecture:1")],
                "attenuation",
            ),
            (vec![("light", "0,1,0"), ("ip", "1"), ("ip", "2")], "ip"),
            (vec![("ip", "1")], "ip"),
            (vec![("x", "3")], "y"),
            (vec![("tessellation", "1")], "tessellation"),
            (vec![("colour", "1")], "colour"),
            (vec![("kd", "1"), ("kd", "2")], "kd"),
            (vec![("incidence", "120")], "incidence"),
        ] {
            let (named, message) = error(&query);
            assert_eq!(named, parameter, "{query:?}: {message}");
            assert!(message.starts_with(parameter), "{query:?}: {message}");
            assert!(!message.contains('\n'), "{message}");
        }
    }
}
