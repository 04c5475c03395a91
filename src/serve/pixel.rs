//! `GET /api/pixel`: the term-by-term breakdown behind one pixel, for the model shown and
//! for the analytic reference, as `shadelab eval` gives it.
//!
//! In: the view (with `x`, `y`), its scene and prepared scene, the frame of the model shown.
//! Out: one JSON object whose top level has the keys of `shadelab eval --json` (`n`, `v`,
//! `eye_distance`, `ambient`, `diffuse`, `specular`, `transmitted`, `total`, `lights`,
//! `precision`, `specular_model`), the same numbers `eval` prints for the same inputs, plus
//! where they come from (`polygon`, `corners` with their weights, `point`), the lines of the
//! breakdown as `eval` prints them, the `eval` command line that reproduces them, the
//! rendered `pixel` colour, and `reference`: the same for the exact surface point.
//! Gouraud lights the corners, not the pixel: its top level is the corners' terms
//! interpolated with the pixel's weights (`render::probe::interpolate`), and each corner has
//! its own terms, breakdown and `eval` command.

use super::ApiError;
use super::frame::Rendered;
use super::params::{LightInput, Model, View};
use crate::illum::spec::{attenuation_spec, light_spec};
use crate::illum::{Lighting, Material, SpecularModel, Terms, Viewer, report};
use crate::math::{Real, Rgb};
use crate::render::probe::{PixelTerms, SurfacePoint, pixel_terms, reference_terms, terms_at};
use crate::render::{Precision, Prepared, RenderOptions, viewer};
use glam::DVec3;
use serde_json::{Value, json};

fn triple(v: DVec3) -> String {
    format!("{:?},{:?},{:?}", v.x, v.y, v.z)
}

fn colour_text(c: Rgb<f64>) -> String {
    if c.is_grey() {
        format!("{:?}", c.r)
    } else {
        format!("{:?},{:?},{:?}", c.r, c.g, c.b)
    }
}

/// Shell-quotes an argument when it needs it.
fn quoted(arg: &str) -> String {
    let plain = arg
        .chars()
        .all(|c| c.is_ascii_alphanumeric() || matches!(c, ',' | '.' | '-' | '_' | ':' | '/' | '+' | '='));
    if plain {
        arg.to_string()
    } else {
        format!("'{}'", arg.replace('\'', "'\\''"))
    }
}

/// The lights as `eval` flags: the request's own text when it gave the lights, else the
/// scene's lights written out.
fn light_flags(view: &View, lighting: &Lighting<f64>) -> Vec<(String, String)> {
    let mut flags = Vec::new();
    match &view.lights {
        Some(lights) => {
            for LightInput {
                spec,
                intensity_text,
                attenuation_text,
                ..
            } in lights
            {
                flags.push(("--light".into(), spec.clone()));
                flags.push(("--ip".into(), intensity_text.clone()));
                flags.push(("--attenuation".into(), attenuation_text.clone()));
            }
        }
        None => {
            for light in &lighting.lights {
                flags.push(("--light".into(), light_spec(light)));
                flags.push(("--ip".into(), colour_text(light.intensity())));
                flags.push(("--attenuation".into(), attenuation_spec(light.attenuation())));
            }
        }
    }
    flags
}

/// The `shadelab eval` arguments that evaluate `material` at `position` with `normal`.
pub fn eval_args(
    view: &View,
    prepared: &Prepared,
    material: &Material<f64>,
    position: DVec3,
    normal: DVec3,
    precision: Precision,
) -> Vec<String> {
    let lighting = &prepared.lighting;
    let mut flags: Vec<(String, String)> = vec![
        ("--normal".into(), triple(normal)),
        ("--position".into(), triple(position)),
    ];
    match viewer::<f64>(prepared) {
        Viewer::Position(eye) => flags.push(("--eye".into(), triple(eye))),
        Viewer::Direction(d) => flags.push(("--view".into(), triple(d))),
    }
    flags.extend(light_flags(view, lighting));
    flags.push(("--ia".into(), colour_text(lighting.ambient)));
    flags.push(("--ka".into(), colour_text(material.ambient())));
    flags.push(("--kd".into(), colour_text(material.diffuse())));
    flags.push(("--ks".into(), colour_text(material.specular())));
    flags.push(("--n".into(), format!("{:?}", material.shininess())));
    if let Some(it) = lighting.transmitted {
        flags.push(("--it".into(), colour_text(it)));
        flags.push(("--kt".into(), colour_text(material.transmission())));
    }
    let mut args = vec!["eval".to_string()];
    for (flag, value) in flags {
        args.push(flag);
        args.push(value);
    }
    if lighting.specular_model == SpecularModel::Blinn {
        args.push("--blinn".into());
    }
    args.push("--precision".into());
    args.push(precision.name().into());
    args.push("--json".into());
    args
}

/// The command line of [`eval_args`], shell-quoted.
fn command(args: &[String]) -> String {
    let words: Vec<String> = args.iter().map(|a| quoted(a)).collect();
    format!("shadelab {}", words.join(" "))
}

/// `eval --json`'s object for `terms`, with the breakdown lines `eval` prints.
fn terms_json<T: Real>(
    terms: &Terms<T>,
    material: &Material<f64>,
    lighting: &Lighting<f64>,
    position: DVec3,
) -> Value {
    let mut value = serde_json::to_value(terms).unwrap_or(Value::Null);
    value["precision"] = T::NAME.into();
    value["specular_model"] = serde_json::to_value(lighting.specular_model).unwrap_or(Value::Null);
    let model = match lighting.specular_model {
        SpecularModel::Phong => "Phong, V·R",
        SpecularModel::Blinn => "Blinn–Phong, N·H",
    };
    let mut lines = vec![format!(
        "Phong illumination at P = {}   [{}, specular: {model}]",
        report::vector(position),
        T::NAME
    )];
    lines.extend(report::breakdown(
        terms,
        &material.convert::<T>(),
        &lighting.convert::<T>(),
        "  ",
    ));
    value["breakdown"] = lines.into();
    value
}

/// The JSON of a pixel of the model shown (`rendered`, a flat, Gouraud or Phong frame).
fn shaded<T: Real>(
    view: &View,
    prepared: &Prepared,
    options: &RenderOptions,
    rendered: &Rendered,
    x: u32,
    y: u32,
) -> Result<Value, ApiError> {
    let fb = &rendered.framebuffer;
    let failed = |e: crate::Error| ApiError::bad_request("x", e.to_string());
    let Some(PixelTerms {
        source,
        terms,
        corners,
    }) = pixel_terms::<T>(prepared, options, fb, x, y).map_err(failed)?
    else {
        return Ok(json!({ "covered": false }));
    };
    let material = prepared.objects[source.object].material;
    let lighting = &prepared.lighting;
    let position = source.point.map_or_else(
        || {
            source
                .corners
                .iter()
                .fold(DVec3::ZERO, |s, c| s + c.position * c.weight)
        },
        |p| p.position,
    );
    let mut value = terms_json(&terms, &material, lighting, position);
    let corner_json: Vec<Value> = source
        .corners
        .iter()
        .enumerate()
        .map(|(i, c)| {
            let mut corner = json!({
                "vertex": c.vertex,
                "position": c.position.to_array(),
                "normal": c.normal.to_array(),
                "weight": c.weight,
            });
            if let Some(t) = corners.get(i) {
                corner["terms"] = terms_json(t, &material, lighting, c.position);
                corner["eval"] = command(&eval_args(
                    view,
                    prepared,
                    &material,
                    c.position,
                    c.normal,
                    options.precision,
                ))
                .into();
            }
            corner
        })
        .collect();
    value["covered"] = true.into();
    value["object"] = source.object.into();
    value["polygon"] = source.polygon.into();
    value["object_polygon"] = source.object_polygon.into();
    value["corners"] = corner_json.into();
    value["pixel"] = fb.get(x, y).channels().to_vec().into();
    match source.point {
        Some(point) => lit_at(&mut value, view, prepared, &material, point, options.precision),
        None => {
            value["point"] = Value::Null;
            value["interpolated"] =
                "Gouraud lights the corners; these are their terms interpolated with the pixel's weights"
                    .into();
        }
    }
    Ok(value)
}

/// Where the lighting was evaluated (`point`) and the `eval` command that repeats it.
fn lit_at(
    value: &mut Value,
    view: &View,
    prepared: &Prepared,
    material: &Material<f64>,
    point: SurfacePoint,
    precision: Precision,
) {
    value["point"] = json!({ "position": point.position.to_array(), "normal": point.normal.to_array() });
    let args = eval_args(view, prepared, material, point.position, point.normal, precision);
    value["eval"] = command(&args).into();
    value["eval_args"] = args.into();
}

/// The reference's breakdown at the pixel, or why there is none.
fn reference_json(view: &View, prepared: &Prepared, x: u32, y: u32) -> Value {
    if !prepared.has_exact_surfaces() {
        return json!({ "available": false, "why": "the analytic reference exists for scenes of spheres, planes and cylinders only" });
    }
    match reference_terms(prepared, x, y) {
        Ok(None) => json!({ "available": true, "covered": false }),
        Ok(Some((point, object, terms))) => {
            let material = prepared.objects[object].material;
            let mut value = terms_json(&terms, &material, &prepared.lighting, point.position);
            let args = eval_args(
                view,
                prepared,
                &material,
                point.position,
                point.normal,
                Precision::F64,
            );
            value["available"] = true.into();
            value["covered"] = true.into();
            value["object"] = object.into();
            value["point"] =
                json!({ "position": point.position.to_array(), "normal": point.normal.to_array() });
            value["eval"] = command(&args).into();
            value["eval_args"] = args.into();
            value
        }
        Err(e) => json!({ "available": false, "why": e.to_string() }),
    }
}

/// The whole answer of `/api/pixel`.
pub fn pixel(
    view: &View,
    prepared: &Prepared,
    options: &RenderOptions,
    rendered: Option<&Rendered>,
) -> Result<Value, ApiError> {
    let (x, y) = view
        .pixel
        .ok_or_else(|| ApiError::bad_request("x", "x: give the pixel as x and y"))?;
    if x >= prepared.width || y >= prepared.height {
        return Err(ApiError::bad_request(
            "x",
            format!(
                "x: ({x}, {y}) is outside the {}×{} image",
                prepared.width, prepared.height
            ),
        ));
    }
    let mut value = match (view.model, rendered) {
        (Model::Shaded(_), Some(rendered)) => match options.precision {
            Precision::F64 => shaded::<f64>(view, prepared, options, rendered, x, y)?,
            Precision::F32 => shaded::<f32>(view, prepared, options, rendered, x, y)?,
        },
        (Model::Reference, _) => {
            let mut r = reference_json(view, prepared, x, y);
            if r["available"] == false {
                return Err(ApiError::bad_request(
                    "model",
                    format!("model: {}", r["why"].as_str().unwrap_or("")),
                ));
            }
            r["reference"] = Value::Null;
            r
        }
        _ => {
            return Err(ApiError::bad_request(
                "model",
                "model: choose one model (flat, gouraud, phong or reference) for a pixel",
            ));
        }
    };
    value["x"] = x.into();
    value["y"] = y.into();
    value["model"] = view.model.name().into();
    if matches!(view.model, Model::Shaded(_)) {
        value["reference"] = reference_json(view, prepared, x, y);
    }
    Ok(value)
}

/// The material and lighting behind a surface point, for the exercise export: the point
/// lit for the pixel (Gouraud: the corners' interpolated point and normal).
pub fn exported_point(
    prepared: &Prepared,
    options: &RenderOptions,
    rendered: &Rendered,
    x: u32,
    y: u32,
) -> Result<Option<(usize, DVec3, DVec3)>, ApiError> {
    let failed = |e: crate::Error| ApiError::bad_request("x", e.to_string());
    let Some(p) = pixel_terms::<f64>(prepared, options, &rendered.framebuffer, x, y).map_err(failed)? else {
        return Ok(None);
    };
    let (position, normal) = match p.source.point {
        Some(point) => (point.position, point.normal),
        None => p
            .source
            .corners
            .iter()
            .fold((DVec3::ZERO, DVec3::ZERO), |(sp, sn), c| {
                (sp + c.position * c.weight, sn + c.normal * c.weight)
            }),
    };
    // Checked here so the exercise's solver cannot meet a degenerate point.
    terms_at::<f64>(prepared, p.source.object, position, normal).map_err(failed)?;
    Ok(Some((p.source.object, position, normal)))
}
